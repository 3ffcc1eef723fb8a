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
  plan_cfg.c
  zone.c
  utm.c
  carp.c
  carp_out.c
  run_carp.c
  geotrack.c)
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
