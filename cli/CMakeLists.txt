# The `chute` command-line tool: YAML config in, landing-dispersion files out.
# Needs libyaml (Debian: libyaml-dev). Configure with -DCHUTE_BUILD_CLI=OFF to skip it.
# The config reader is chute_config_core (config_sources.cmake), shared with libchute_config.
include(${CMAKE_CURRENT_SOURCE_DIR}/config_sources.cmake)

# Everything but main() is a static library, so that the unit tests (tests/cli) can call
# the schema, the config reader and the drift estimate directly.
add_library(chute_cli_core STATIC
  args.c
  configjson.c
  mcexec.c
  run_mc.c
  run_sim.c
  run_study.c
  run_sensitivity.c
  sensitivity_out.c
  until.c
  run_sweep.c
  weather_columns.c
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
  geofile.c
  interrupt.c
  limits.c
  progress.c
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
target_link_libraries(chute_cli_core PUBLIC chute_config_core chute m)

# The target is chute_cli (the name `chute` belongs to the library); the program is `chute`.
add_executable(chute_cli main.c)
set_target_properties(chute_cli PROPERTIES OUTPUT_NAME chute
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(chute_cli PRIVATE chute_cli_core)
install(TARGETS chute_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
