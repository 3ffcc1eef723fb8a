# The `chute` command-line tool: YAML config in, landing-dispersion files out.
# Needs libyaml (Debian: libyaml-dev). Configure with -DCHUTE_BUILD_CLI=OFF to skip it.
find_package(PkgConfig QUIET)
if(PKG_CONFIG_FOUND)
  pkg_check_modules(YAML QUIET IMPORTED_TARGET GLOBAL yaml-0.1)
endif()
if(TARGET PkgConfig::YAML)
  set(CHUTE_CLI_YAML PkgConfig::YAML)
else()
  # No pkg-config file (some distributions): look for the header and library directly.
  find_path(YAML_INCLUDE_DIR yaml.h)
  find_library(YAML_LIBRARY yaml)
  if(NOT YAML_INCLUDE_DIR OR NOT YAML_LIBRARY)
    message(FATAL_ERROR "libyaml not found (needed by the chute tool): on Debian, apt-get install -y libyaml-dev; "
                        "or configure with -DCHUTE_BUILD_CLI=OFF")
  endif()
  add_library(chute_cli_yaml INTERFACE)
  target_include_directories(chute_cli_yaml INTERFACE ${YAML_INCLUDE_DIR})
  target_link_libraries(chute_cli_yaml INTERFACE ${YAML_LIBRARY})
  set(CHUTE_CLI_YAML chute_cli_yaml)
endif()

# Everything but main() is a static library, so that the unit tests (tests/cli) can call
# the schema, the config reader and the drift estimate directly.
add_library(chute_cli_core STATIC
  args.c
  config.c
  schema.c
  config_yaml.c
  config_value.c
  config_rules.c
  configjson.c
  csvtable.c
  build.c
  mcexec.c
  run_mc.c
  run_sim.c
  run_study.c
  run_profile.c
  run_keys.c
  drift.c
  results.c
  report.c
  outfile.c
  json.c
  svg.c
  plot.c
  figures.c
  geo.c
  geofile.c
  interrupt.c
  limits.c
  progress.c
  weather_cfg.c
  deploy_cfg.c
  deploy_build.c
  weather_build.c
  weather_grib.c
  fingerprint.c
  shard.c
  checkpoint.c
  run_scale.c
  run_merge.c
  mpi_env.c)
# POSIX for fsync, isatty, sigaction, clock_gettime, mkdir. CHUTE_EXPERIMENTAL: the case-P
# fixtures (the defaults and `chute study` are reference case P).
target_compile_definitions(chute_cli_core PUBLIC _POSIX_C_SOURCE=200809L CHUTE_EXPERIMENTAL)
target_include_directories(chute_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(chute_cli_core PUBLIC chute ${CHUTE_CLI_YAML} m)
# GRIB2 profiles through the optional component (lib/grib), when this build has it.
if(TARGET chute_grib)
  target_link_libraries(chute_cli_core PUBLIC chute_grib)
  target_compile_definitions(chute_cli_core PUBLIC CHUTE_CLI_HAVE_GRIB)
endif()

# The target is chute_cli (the name `chute` belongs to the library); the program is `chute`.
add_executable(chute_cli main.c)
set_target_properties(chute_cli PROPERTIES OUTPUT_NAME chute
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(chute_cli PRIVATE chute_cli_core)
install(TARGETS chute_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# Issue 14: `chute mc` over MPI ranks (cli/mpi_run.c, compiled into the program only: the
# core library and its tests stay without MPI). AUTO builds it when find_package(MPI) finds
# an MPI (Debian: libopenmpi-dev, openmpi-bin; tools/deps.sh installs them).
set(CHUTE_WITH_MPI AUTO CACHE STRING "chute mc over MPI ranks: AUTO (when MPI is found), ON, OFF")
set_property(CACHE CHUTE_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
set(CHUTE_CLI_HAS_MPI OFF CACHE INTERNAL "the chute program was built with MPI")
if(NOT CHUTE_WITH_MPI STREQUAL "OFF")
  if(CHUTE_WITH_MPI STREQUAL "ON")
    find_package(MPI REQUIRED COMPONENTS C)
  else()
    find_package(MPI QUIET COMPONENTS C)
  endif()
  if(MPI_C_FOUND)
    target_sources(chute_cli PRIVATE mpi_run.c)
    target_compile_definitions(chute_cli PRIVATE CHUTE_WITH_MPI)
    target_link_libraries(chute_cli PRIVATE MPI::MPI_C)
    set(CHUTE_CLI_HAS_MPI ON CACHE INTERNAL "the chute program was built with MPI")
    message(STATUS "chute: MPI runs of chute mc (${MPI_C_LIBRARIES})")
  else()
    message(STATUS "chute: no MPI found: chute mc runs in one process (CHUTE_WITH_MPI=${CHUTE_WITH_MPI})")
  endif()
endif()
