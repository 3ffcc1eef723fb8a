cmake_minimum_required(VERSION 3.16)
project(chute VERSION 1.3.0 DESCRIPTION "Parachute-payload descent and landing dispersion" LANGUAGES C)

# SONAME version (libchute.so.1): bumped only by a release that breaks the ABI, together with a
# new baseline abi/libchute.so.<n>.abi (docs/api.md, "Versioning"; tools/abi-baseline.sh).
set(CHUTE_SOVERSION 1)

# POSIX only: the Monte Carlo driver uses pthreads and the shared library ELF symbol versions.
if(WIN32)
  message(FATAL_ERROR "libchute supports POSIX systems only (docs/api.md, \"Platforms\")")
endif()

# Tests and the CLI need cmocka and libyaml; a library-only build needs neither. AUTO (the
# default) builds them when their dependency is found and says so when it is not; ON requires
# it (tools/test.sh uses ON, so that a missing cmocka cannot turn the suite into a silent pass).
set(CHUTE_BUILD_TESTS AUTO CACHE STRING "Build the test suite: AUTO (if cmocka is found), ON, OFF")
set(CHUTE_BUILD_CLI AUTO CACHE STRING "Build the chute command-line tool: AUTO (if libyaml is found), ON, OFF")
set_property(CACHE CHUTE_BUILD_TESTS PROPERTY STRINGS AUTO ON OFF)
set_property(CACHE CHUTE_BUILD_CLI PROPERTY STRINGS AUTO ON OFF)
option(CHUTE_BUILD_BENCH "Build the benchmarks and the paper study program" ON)
option(CHUTE_ABI_CHECK "Build the library with -g and require the abidiff check to run (tools/test.sh)" OFF)
option(CHUTE_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(CHUTE_SANITIZE_THREAD "Build with ThreadSanitizer (the Monte Carlo driver's threads)" OFF)
option(CHUTE_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang only; tools/fuzz.sh)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

include(GNUInstallDirs)

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  add_compile_options(-Wall -Wextra -Wshadow -Wstrict-prototypes -Wmissing-prototypes -Wno-unused-parameter)
  # Bit-reproducibility: no fused multiply-add contraction, so a result does not depend
  # on whether the compiler or CPU chose to fuse (docs/model.md, "Reproducibility").
  add_compile_options(-ffp-contract=off)
endif()

if(CHUTE_SANITIZE AND CHUTE_SANITIZE_THREAD)
  message(FATAL_ERROR "CHUTE_SANITIZE and CHUTE_SANITIZE_THREAD cannot be combined")
endif()
if(CHUTE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CHUTE_SANITIZE_THREAD)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(CHUTE_FUZZ)
  if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CHUTE_FUZZ needs clang (libFuzzer): configure with CC=clang (tools/fuzz.sh does)")
  endif()
  # Coverage feedback for libFuzzer in everything the harnesses reach: library and tool.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

set(CHUTE_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "Read-only shared project material (tests only)")

# Resolves AUTO/ON/OFF of option VAR into a plain ON/OFF variable of the same name (it shadows
# the cache entry, so every `if(VAR)` below and in the subdirectories sees the decision).
# FOUND: whether the dependency WHAT is there; HINT: how to get it.
function(chute_resolve_auto var found what skipped hint)
  string(TOUPPER "${${var}}" value)
  if(value STREQUAL "AUTO")
    if(found)
      set(value ON)
    else()
      message(WARNING "${what} not found: ${skipped} (${var}=AUTO). ${hint}; -D${var}=OFF silences this warning.")
      set(value OFF)
    endif()
  elseif(${var})
    if(NOT found)
      message(FATAL_ERROR "${var}=${${var}} but ${what} was not found. ${hint}, or configure with -D${var}=OFF.")
    endif()
    set(value ON)
  else()
    set(value OFF)
  endif()
  set(${var} ${value} PARENT_SCOPE)
endfunction()

if(NOT CHUTE_BUILD_TESTS STREQUAL "OFF")
  find_path(CMOCKA_INCLUDE_DIR cmocka.h)
  find_library(CMOCKA_LIBRARY cmocka)
endif()
set(chute_have_cmocka OFF)
if(CMOCKA_INCLUDE_DIR AND CMOCKA_LIBRARY)
  set(chute_have_cmocka ON)
endif()
chute_resolve_auto(CHUTE_BUILD_TESTS ${chute_have_cmocka} "cmocka (the unit-test framework)"
  "the tests are not built" "On Debian: apt-get install -y libcmocka-dev")

set(chute_have_yaml OFF)
if(NOT CHUTE_BUILD_CLI STREQUAL "OFF" AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  # The same search as cli/CMakeLists.txt (pkg-config, else the header and the library).
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(CHUTE_YAML_PROBE QUIET yaml-0.1)
  endif()
  find_path(YAML_INCLUDE_DIR yaml.h)
  find_library(YAML_LIBRARY yaml)
  if(CHUTE_YAML_PROBE_FOUND OR (YAML_INCLUDE_DIR AND YAML_LIBRARY))
    set(chute_have_yaml ON)
  endif()
endif()
chute_resolve_auto(CHUTE_BUILD_CLI ${chute_have_yaml} "libyaml (the chute tool's config parser)"
  "the chute tool is not built" "On Debian: apt-get install -y libyaml-dev")

# Installs the pkg-config file made from TEMPLATE (pkgconfig/NAME.pc.in, with @CHUTE_PC_PREFIX@)
# into LIBDIR/pkgconfig. With a relative LIBDIR (the usual case) the prefix is spelt from the
# file's own place, ${pcfiledir}/../.. (one more .. a level of LIBDIR: lib/x86_64-linux-gnu),
# so a moved or unpacked prefix still works; with an absolute LIBDIR it is the install prefix.
function(chute_install_pkgconfig template)
  get_filename_component(name ${template} NAME)
  string(REGEX REPLACE "\\.in$" "" name "${name}")
  if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
    set(CHUTE_PC_PREFIX "@CHUTE_PC_PREFIX@") # kept as a placeholder until install time
    configure_file(${template} ${CMAKE_CURRENT_BINARY_DIR}/${name}.in @ONLY)
    install(CODE "set(CHUTE_PC_PREFIX \"\${CMAKE_INSTALL_PREFIX}\")
      configure_file(\"${CMAKE_CURRENT_BINARY_DIR}/${name}.in\" \"${CMAKE_CURRENT_BINARY_DIR}/${name}\" @ONLY)")
  else()
    string(REGEX REPLACE "/+$" "" libdir "${CMAKE_INSTALL_LIBDIR}")
    string(REGEX REPLACE "[^/]+" ".." ups "${libdir}")
    set(CHUTE_PC_PREFIX "\${pcfiledir}/../${ups}")
    configure_file(${template} ${CMAKE_CURRENT_BINARY_DIR}/${name} @ONLY)
  endif()
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${name} DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endfunction()

add_subdirectory(lib)
if(CHUTE_FUZZ AND CHUTE_SANITIZE)
  # clang keeps the sanitizer runtime out of shared libraries: libchute.so's (and
  # libchute_config.so's) references to it are resolved by the (fuzzer) executable, so their
  # --no-undefined is lifted, last on the line.
  target_link_libraries(chute PRIVATE "-Wl,-z,undefs")
  if(TARGET chute_config)
    target_link_libraries(chute_config PRIVATE "-Wl,-z,undefs")
  endif()
  if(TARGET chute_grib)
    target_link_libraries(chute_grib PRIVATE "-Wl,-z,undefs")
  endif()
  if(TARGET chute_gdal)
    target_link_libraries(chute_gdal PRIVATE "-Wl,-z,undefs")
  endif()
endif()
if(CHUTE_BUILD_CLI AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt)
  add_subdirectory(cli)
endif()
if(CHUTE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
# The Python package (python/, docs/python.md): installed by cmake --install (CHUTE_INSTALL_PYTHON).
add_subdirectory(python)
if(CHUTE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(CHUTE_FUZZ)
  add_subdirectory(tests/fuzz ${CMAKE_CURRENT_BINARY_DIR}/fuzz)
endif()

# pkg-config file (relocatable: chute_install_pkgconfig above)
chute_install_pkgconfig(${CMAKE_CURRENT_SOURCE_DIR}/pkgconfig/chute.pc.in)

# CMake package: find_package(chute) gives chute::chute (shared) and chute::chute_static
include(CMakePackageConfigHelpers)
install(EXPORT chuteTargets NAMESPACE chute:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chute)
configure_package_config_file(cmake/chuteConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/chuteConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chute)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/chuteConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/chuteConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/chuteConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chute)
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/chute)

# Documentation under share/doc/chute: the manual (docs/), the examples and the licence.
option(CHUTE_INSTALL_DOCS "Install docs/, examples/, README.md and LICENSE under share/doc/chute" ON)
if(CHUTE_INSTALL_DOCS)
  install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
  install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR} PATTERN man EXCLUDE)
  install(DIRECTORY examples DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()
