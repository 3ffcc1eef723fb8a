# Every tests/test_*.c is one cmocka program and one ctest test. Tests link the static
# library so that they can reach internal functions (lib/*/*.h: every component folder, CHUTE_INTERNAL_INCLUDE_DIRS) as well as the public API.
# The top level comes here only when it found cmocka (CHUTE_BUILD_TESTS, CMakeLists.txt).
if(NOT CMOCKA_INCLUDE_DIR OR NOT CMOCKA_LIBRARY)
  message(FATAL_ERROR "cmocka not found: on Debian, apt-get install -y libcmocka-dev")
endif()

file(GLOB CHUTE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
list(REMOVE_ITEM CHUTE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_util.c)
# test_grib.c needs the optional GRIB2 component: built below, when there is one.
list(REMOVE_ITEM CHUTE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_grib.c)
# test_gdal.c needs the optional DEM component: built below, when there is one.
list(REMOVE_ITEM CHUTE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_gdal.c)
# test_config_api.c needs the optional config component: built below, when there is one.
list(REMOVE_ITEM CHUTE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_config_api.c)
list(REMOVE_ITEM CHUTE_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/test_modes_config.c)
foreach(src ${CHUTE_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} test_util.c)
  target_include_directories(${name} PRIVATE ${CHUTE_INTERNAL_INCLUDE_DIRS} ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE chute_static ${CMOCKA_LIBRARY} m)
  target_compile_definitions(${name} PRIVATE
    CHUTE_SHARED_DIR="${CHUTE_SHARED_DIR}" CHUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600)
endforeach()
# The component folders of lib/: no include or source crosses one but through its include path.
add_test(NAME test_layering COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/test_layering.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(test_layering PROPERTIES TIMEOUT 60)

# Without a decimal-comma locale installed test_locale has nothing to test: ctest shows it as
# skipped (its message), not as passed.
set_tests_properties(test_locale PROPERTIES SKIP_REGULAR_EXPRESSION "no decimal-comma locale is installed")

# The GRIB2 component (lib/grib) against the shared libraries, as a program using it links;
# it writes its GRIB2 files with ecCodes itself.
if(TARGET chute_grib)
  add_executable(test_grib test_grib.c test_util.c)
  target_include_directories(test_grib PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${ECCODES_INCLUDE_DIR})
  target_link_libraries(test_grib PRIVATE chute_grib chute ${ECCODES_LIBRARY} ${CMOCKA_LIBRARY} m)
  add_test(NAME test_grib COMMAND test_grib)
  set_tests_properties(test_grib PROPERTIES TIMEOUT 120)
endif()
# The DEM component (lib/gdal) against the shared libraries; it writes its GeoTIFFs with GDAL.
# Without the component ctest lists test_gdal as skipped, saying why.
if(TARGET chute_gdal)
  add_executable(test_gdal test_gdal.c test_util.c)
  target_include_directories(test_gdal PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR} ${GDAL_C_INCLUDE_DIR})
  target_link_libraries(test_gdal PRIVATE chute_gdal chute ${GDAL_C_LIBRARY} ${CMOCKA_LIBRARY} m)
  add_test(NAME test_gdal COMMAND test_gdal)
  set_tests_properties(test_gdal PROPERTIES TIMEOUT 120)
else()
  add_test(NAME test_gdal COMMAND sh -c "echo 'test_gdal skipped: libchute_gdal is not built (GDAL not found: apt-get install -y libgdal-dev, or tools/deps.sh with CHUTE_DEPS_GDAL=1)'; exit 77")
  set_tests_properties(test_gdal PROPERTIES SKIP_RETURN_CODE 77)
endif()
# The config component (lib/config) against the shared libraries, as a program using it
# links; it compares its runs with the chute program's when this build has it. Its exports:
# chute_config_* only, each in lib/config/chute_config.map, SONAME libchute_config.so.1.
if(TARGET chute_config)
  # The linearised modes of a config's descent, loaded as the tool loads it.
  add_executable(test_modes_config test_modes_config.c test_util.c)
  target_include_directories(test_modes_config PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_modes_config PRIVATE chute_config chute ${CMOCKA_LIBRARY} m)
  target_compile_definitions(test_modes_config PRIVATE CHUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME test_modes_config COMMAND test_modes_config)
  set_tests_properties(test_modes_config PROPERTIES TIMEOUT 120)
  add_executable(test_config_api test_config_api.c test_util.c)
  target_include_directories(test_config_api PRIVATE ${CMOCKA_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_config_api PRIVATE chute_config chute ${CMOCKA_LIBRARY} m)
  target_compile_definitions(test_config_api PRIVATE _POSIX_C_SOURCE=200809L CHUTE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(TARGET chute_cli)
    target_compile_definitions(test_config_api PRIVATE CHUTE_CLI_PATH="$<TARGET_FILE:chute_cli>")
    add_dependencies(test_config_api chute_cli)
  endif()
  add_test(NAME test_config_api COMMAND test_config_api)
  set_tests_properties(test_config_api PROPERTIES TIMEOUT 300)
  if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
    add_test(NAME abi_config_symbols
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_config_symbols.sh $<TARGET_FILE:chute_config>
              ${PROJECT_SOURCE_DIR}/lib/config/chute_config.map ${PROJECT_SOURCE_DIR}/lib/config/chute/config.h
              ${CMAKE_C_COMPILER} "${CMAKE_CXX_COMPILER}" ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
    set_tests_properties(abi_config_symbols PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 60 LABELS abi)
  endif()
  set(chute_config_install_flags "")
  if(CHUTE_SANITIZE)
    set(chute_config_install_flags "-fsanitize=address,undefined -fno-sanitize-recover=all")
  endif()
  add_test(NAME abi_config_install
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/abi/check_config_install.sh ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
            ${PROJECT_SOURCE_DIR} ${CMAKE_C_COMPILER} ${CMAKE_INSTALL_LIBDIR} ${CMAKE_INSTALL_INCLUDEDIR}
            ${CMAKE_GENERATOR} "${chute_config_install_flags}")
  # The install tests share the build directory's install_manifest.txt: never in parallel.
  set_tests_properties(abi_config_install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120 LABELS abi
    RESOURCE_LOCK chute_install_manifest)
endif()
if(CHUTE_BUILD_CLI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
# Allocation-failure and I/O fault injection (docs/reliability.md).
add_subdirectory(fault)
# Replays of the fuzz corpora (tests/fuzz; a CHUTE_FUZZ=ON build makes the fuzzers instead,
# from the top level).
if(NOT CHUTE_FUZZ)
  add_subdirectory(fuzz)
endif()
# The Python package (python/) through pytest (issue 13).
add_subdirectory(python)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/abi/CMakeLists.txt)
  add_subdirectory(abi)
endif()
