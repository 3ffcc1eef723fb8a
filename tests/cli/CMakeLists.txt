# End-to-end tests of the chute program. Each test is a POSIX shell script run with sh:
#   sh SCRIPT CHUTE CHECKER SOURCE_DIR WORK_DIR
# where CHECKER is check_summary, an independent re-computation of summary.json from
# landings.csv with the library (linked statically). Each test works in its own WORK_DIR.
# The unit tests (cmocka) call the tool's schema and its drift estimate directly.
option(CHUTE_CLI_SLOW_TESTS "Test the exact no-argument `chute mc` default too (1000 samples; ~11 s on 2 idle cores)" ON)

add_executable(cli_check_summary check_summary.c)
target_link_libraries(cli_check_summary PRIVATE chute_static m)

set(CLI_TESTS usage mc examples bad_configs unwritable wellformed profiles interrupt valgrind status golden limits
    dockeys weather deployment symlinks outdir diskfull signals inputs until sensitivity sweep carp zone model shard resume stream
    measured release_inputs realcases turbulence blame report progress terrain modes integrator geotiff geodesy)
if(CHUTE_CLI_SLOW_TESTS)
  list(APPEND CLI_TESTS noarg)
endif()

foreach(t ${CLI_TESTS})
  add_test(NAME cli_${t}
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.sh $<TARGET_FILE:chute_cli> $<TARGET_FILE:cli_check_summary>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-${t})
  # 77: a tool the test needs (xmllint, valgrind) is missing.
  set_tests_properties(cli_${t} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS cli)
endforeach()
set_tests_properties(cli_valgrind PROPERTIES LABELS "cli;valgrind")
# 20 descents of 1440 s (3-DOF), a few seconds on an idle machine.
set_tests_properties(cli_geodesy PROPERTIES TIMEOUT 900)
# A dozen headless-browser page loads, ~10 s each on a loaded machine.
set_tests_properties(cli_report PROPERTIES LABELS "cli;browser" TIMEOUT 900)
if(CHUTE_CLI_SLOW_TESTS)
  set_tests_properties(cli_noarg PROPERTIES LABELS "cli;slow")
endif()

# cmocka unit tests of the tool's parts (tests/CMakeLists.txt found cmocka).
if(CMOCKA_LIBRARY AND CMOCKA_INCLUDE_DIR)
  foreach(t cli_schema cli_drift cli_values cli_utm cli_shard cli_bearing)
    add_executable(test_${t} test_${t}.c ${CMAKE_CURRENT_SOURCE_DIR}/../test_util.c)
    target_include_directories(test_${t} PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..)
    target_link_libraries(test_${t} PRIVATE chute_cli_core ${CMOCKA_LIBRARY} m)
    add_test(NAME test_${t} COMMAND test_${t})
    set_tests_properties(test_${t} PROPERTIES TIMEOUT 120 LABELS cli)
  endforeach()
endif()

# Weather inputs (issue 9): the GRIB entry point of a build without ecCodes (compiled here
# without it, whatever this build has), and, with the GRIB component, the tool on GRIB2
# files written by grib_sample (passed in place of the summary checker).
if(CMOCKA_LIBRARY AND CMOCKA_INCLUDE_DIR)
  add_executable(test_cli_nogrib test_cli_nogrib.c ${CMAKE_CURRENT_SOURCE_DIR}/../test_util.c)
  target_include_directories(test_cli_nogrib PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..
    ${PROJECT_SOURCE_DIR}/lib/config)
  target_link_libraries(test_cli_nogrib PRIVATE chute_static ${CMOCKA_LIBRARY} m)
  add_test(NAME test_cli_nogrib COMMAND test_cli_nogrib)
  set_tests_properties(test_cli_nogrib PROPERTIES TIMEOUT 60 LABELS cli)
  # ... and the GeoTIFF entry point of a build without GDAL, likewise.
  add_executable(test_cli_nogdal test_cli_nogdal.c ${CMAKE_CURRENT_SOURCE_DIR}/../test_util.c)
  target_include_directories(test_cli_nogdal PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..
    ${PROJECT_SOURCE_DIR}/lib/config)
  target_compile_definitions(test_cli_nogdal PRIVATE _POSIX_C_SOURCE=200809L)
  target_link_libraries(test_cli_nogdal PRIVATE chute_static ${CMOCKA_LIBRARY} m)
  add_test(NAME test_cli_nogdal COMMAND test_cli_nogdal)
  set_tests_properties(test_cli_nogdal PROPERTIES TIMEOUT 60 LABELS cli)
endif()
if(TARGET chute_grib)
  add_executable(cli_grib_sample grib_sample.c)
  target_include_directories(cli_grib_sample PRIVATE ${ECCODES_INCLUDE_DIR})
  target_link_libraries(cli_grib_sample PRIVATE ${ECCODES_LIBRARY})
  add_test(NAME cli_grib
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_grib.sh $<TARGET_FILE:chute_cli> $<TARGET_FILE:cli_grib_sample>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-grib)
  set_tests_properties(cli_grib PROPERTIES TIMEOUT 120 LABELS cli)
endif()

# Issue 14: `chute mc` under mpirun (2 and 3 ranks), only when the program was built with
# MPI (cli/CMakeLists.txt, CHUTE_WITH_MPI).
if(CHUTE_CLI_HAS_MPI)
  add_test(NAME cli_mpi
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_mpi.sh $<TARGET_FILE:chute_cli> $<TARGET_FILE:cli_check_summary>
            ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/work-mpi)
  set_tests_properties(cli_mpi PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 LABELS "cli;mpi"
    ENVIRONMENT "CHUTE_MPIEXEC=${MPIEXEC_EXECUTABLE}")
endif()
