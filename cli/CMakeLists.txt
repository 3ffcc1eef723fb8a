# The `chute` command-line tool: YAML config in, landing-dispersion files out.
# Needs libyaml (Debian: libyaml-dev). Configure with -DCHUTE_BUILD_CLI=OFF to skip it.
# The config reader is chute_config_core (lib/config/CMakeLists.txt), shared with libchute_config.

# Everything but main() is a static library, so that the unit tests (tests/cli) can call
# the schema, the config reader and the drift estimate directly. By role, each folder with
# its own include path, as lib/'s components (tests/test_layering.sh checks it):
#   out/  the outputs (results and their statistics, JSON, SVG plots and figures, report.html
#         and its assets, geographic files, the summaries, P(in zone) per zone, the CARP
#         window curve, the --until entry and line): sees only itself, the config component
#         and the public API. What it needs of the commands (a signal's stop, the stability
#         check, the --set options) it is handed as parameters.
#   cmd/  the commands (arguments, the run_* of each command, execution, progress, shards,
#         checkpoints, MPI, the --until run, the streaming runs): sees everything.
# The planning itself (zones, CARP, --until, streaming statistics) is the library's, lib/plan;
# the top of cli/ holds only this file and completion/ (tests/test_layering.sh checks it).
add_library(chute_cli_out OBJECT
  out/opening.c
  out/configjson.c
  out/sensitivity_out.c
  out/weather_columns.c
  out/results.c
  out/report.c
  out/outfile.c
  out/json.c
  out/svg.c
  out/plot.c
  out/figures.c
  out/geofile.c
  out/utm.c
  out/carp_out.c
  out/geotrack.c
  out/html_data.c
  out/html_page.c
  out/html_report.c
  out/terrain_stats.c
  out/zone.c
  out/carp.c
  out/until_out.c
  ${CMAKE_CURRENT_BINARY_DIR}/html_assets.c)
target_compile_definitions(chute_cli_out PRIVATE _POSIX_C_SOURCE=200809L CHUTE_EXPERIMENTAL)
target_include_directories(chute_cli_out PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/out
  ${PROJECT_SOURCE_DIR}/lib/shared)
target_link_libraries(chute_cli_out PRIVATE chute_config_core chute)
add_library(chute_cli_core STATIC
  cmd/args.c
  cmd/mcexec.c
  cmd/run_mc.c
  cmd/run_sim.c
  cmd/run_study.c
  cmd/run_sensitivity.c
  cmd/until.c
  cmd/run_sweep.c
  cmd/run_profile.c
  cmd/run_keys.c
  cmd/drift.c
  cmd/stability.c
  cmd/interrupt.c
  cmd/limits.c
  cmd/progress.c
  cmd/run_carp.c
  cmd/fingerprint.c
  cmd/shard.c
  cmd/checkpoint.c
  cmd/run_scale.c
  cmd/run_merge.c
  cmd/stream.c
  cmd/stream_stats.c
  cmd/mpi_env.c
  cmd/nominal.c
  cmd/run_report.c
  $<TARGET_OBJECTS:chute_cli_out>)
# report.html's script, style sheet and map library, read into the program at build time
# (cmake/EmbedAssets.cmake): the program needs no file at run time. Leaflet is Debian's
# libjs-leaflet (BSD-2-clause); without it the report draws its own SVG view and says so.
set(CHUTE_LEAFLET_DIR /usr/share/javascript/leaflet CACHE PATH
    "Leaflet (leaflet.js/leaflet.min.js and leaflet.css) inlined into report.html; empty: none")
include(${PROJECT_SOURCE_DIR}/cmake/EmbedAssets.cmake)
chute_embed_assets(OUT ${CMAKE_CURRENT_BINARY_DIR}/html_assets.c LEAFLET_DIR "${CHUTE_LEAFLET_DIR}"
  ASSETS report_js=${CMAKE_CURRENT_SOURCE_DIR}/out/report/report.js
         report_css=${CMAKE_CURRENT_SOURCE_DIR}/out/report/report.css)
set(CHUTE_REPORT_HAS_LEAFLET ${CHUTE_REPORT_HAS_LEAFLET} CACHE INTERNAL "report.html has Leaflet inside")
if(CHUTE_REPORT_HAS_LEAFLET)
  message(STATUS "chute: report.html with Leaflet from ${CHUTE_LEAFLET_DIR}")
else()
  message(STATUS "chute: no Leaflet in ${CHUTE_LEAFLET_DIR} (Debian: libjs-leaflet): report.html draws its own SVG view")
endif()

# POSIX for fsync, isatty, sigaction, clock_gettime, mkdir. CHUTE_EXPERIMENTAL: the case-P
# fixtures (the defaults and `chute study` are reference case P).
target_compile_definitions(chute_cli_core PUBLIC _POSIX_C_SOURCE=200809L CHUTE_EXPERIMENTAL)
# lib/shared: now_s (now.h), the one clock of the tool and of the Monte Carlo driver.
target_include_directories(chute_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/cmd
  ${CMAKE_CURRENT_SOURCE_DIR}/out ${PROJECT_SOURCE_DIR}/lib/shared)
target_link_libraries(chute_cli_core PUBLIC chute_config_core chute m)

# The target is chute_cli (the name `chute` belongs to the library); the program is `chute`.
add_executable(chute_cli cmd/main.c)
set_target_properties(chute_cli PROPERTIES OUTPUT_NAME chute
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(chute_cli PRIVATE chute_cli_core)
install(TARGETS chute_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# `chute mc` over MPI ranks (cli/cmd/mpi_run.c, compiled into the program only: the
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
    target_sources(chute_cli PRIVATE cmd/mpi_run.c)
    target_compile_definitions(chute_cli PRIVATE CHUTE_WITH_MPI)
    target_link_libraries(chute_cli PRIVATE MPI::MPI_C)
    set(CHUTE_CLI_HAS_MPI ON CACHE INTERNAL "the chute program was built with MPI")
    message(STATUS "chute: MPI runs of chute mc (${MPI_C_LIBRARIES})")
  else()
    message(STATUS "chute: no MPI found: chute mc runs in one process (CHUTE_WITH_MPI=${CHUTE_WITH_MPI})")
  endif()
endif()

# Man pages chute(1) and chute-COMMAND(1), made by help2man from the program's own --help and
# --version (cmake/chute_man.cmake; docs/man/*.h2m add the SEE ALSO, FILES and ENVIRONMENT
# sections), and the bash completion (cli/completion/chute.bash): installed with the program.
set(CHUTE_BUILD_MAN AUTO CACHE STRING "Make and install the man pages with help2man: AUTO (if help2man is found), ON, OFF")
set_property(CACHE CHUTE_BUILD_MAN PROPERTY STRINGS AUTO ON OFF)
if(NOT CHUTE_BUILD_MAN STREQUAL "OFF")
  find_program(CHUTE_HELP2MAN help2man)
endif()
set(chute_have_help2man OFF)
if(CHUTE_HELP2MAN)
  set(chute_have_help2man ON)
endif()
chute_resolve_auto(CHUTE_BUILD_MAN ${chute_have_help2man} "help2man (the man pages)" "no man pages are made"
  "On Debian: apt-get install -y help2man")
set(CHUTE_BUILD_MAN ${CHUTE_BUILD_MAN} CACHE INTERNAL "")
set(chute_man_commands
  "|landing point and dispersion of an unguided parachute-payload system under random gusts"
  "mc|Monte Carlo landing-dispersion study"
  "sim|one trajectory: the nominal one, or Monte Carlo sample i"
  "carp|computed air release point (CARP) and release window for a drop zone"
  "study|the paper's Table 3 grid, or a sweep of one or two config keys"
  "sensitivity|which uncertain input drives the scatter (Sobol indices, or regression)"
  "atmosphere|the atmosphere of a config as CSV"
  "wind|the wind profile of a config as CSV"
  "config-keys|every config key with its type, default, bounds and description"
  "merge|the outputs of a whole Monte Carlo run from the shard files of chute mc --shard"
  "report|the report page (map, landings, zones, summary) of an output directory")
if(CHUTE_BUILD_MAN)
  set(chute_man_pages "")
  foreach(entry ${chute_man_commands})
    string(FIND "${entry}" "|" bar)
    string(SUBSTRING "${entry}" 0 ${bar} cmd)
    math(EXPR bar "${bar} + 1")
    string(SUBSTRING "${entry}" ${bar} -1 name)
    if(cmd STREQUAL "")
      set(page ${CMAKE_CURRENT_BINARY_DIR}/man/chute.1)
      set(inc ${PROJECT_SOURCE_DIR}/docs/man/chute.h2m)
    else()
      set(page ${CMAKE_CURRENT_BINARY_DIR}/man/chute-${cmd}.1)
      set(inc ${PROJECT_SOURCE_DIR}/docs/man/command.h2m)
    endif()
    add_custom_command(OUTPUT ${page}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/man
      COMMAND ${CMAKE_COMMAND} -DHELP2MAN=${CHUTE_HELP2MAN} -DCHUTE=$<TARGET_FILE:chute_cli> -DCMD=${cmd}
              "-DNAME=${name}" -DINCLUDE=${inc} -DOUT=${page} -P ${PROJECT_SOURCE_DIR}/cmake/chute_man.cmake
      DEPENDS chute_cli ${inc} ${PROJECT_SOURCE_DIR}/cmake/chute_man.cmake
      COMMENT "help2man: ${page}" VERBATIM)
    list(APPEND chute_man_pages ${page})
  endforeach()
  add_custom_target(chute_man ALL DEPENDS ${chute_man_pages})
  install(FILES ${chute_man_pages} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/completion/chute.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
  RENAME chute)
