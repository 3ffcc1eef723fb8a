# lib/config: the YAML config format: the reader, the key schema and its rules, the builders of
# the library handles (chute_config_core), and libchute_config, its public face (config_api.c).
# Uses the public API of libchute (and of libchute_grib when built), lib/shared and libyaml;
# never libchute's internal headers. The chute tool links chute_config_core, so a file means
# the same in `chute` and through this API. CHUTE_WITH_CONFIG: AUTO (default), ON, OFF.
set(CHUTE_WITH_CONFIG AUTO CACHE STRING "Build the config component libchute_config: AUTO (if libyaml is found), ON, OFF")
set_property(CACHE CHUTE_WITH_CONFIG PROPERTY STRINGS AUTO ON OFF)
set(chute_have_libyaml OFF)
if(NOT CHUTE_WITH_CONFIG STREQUAL "OFF")
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(CHUTE_CONFIG_YAML_PROBE QUIET yaml-0.1)
  endif()
  find_path(YAML_INCLUDE_DIR yaml.h)
  find_library(YAML_LIBRARY yaml)
  if(CHUTE_CONFIG_YAML_PROBE_FOUND OR (YAML_INCLUDE_DIR AND YAML_LIBRARY))
    set(chute_have_libyaml ON)
  endif()
endif()
chute_resolve_auto(CHUTE_WITH_CONFIG ${chute_have_libyaml} "libyaml (the config reader)"
  "libchute_config is not built" "On Debian: apt-get install -y libyaml-dev")
set(CHUTE_WITH_CONFIG ${CHUTE_WITH_CONFIG} PARENT_SCOPE)
# chute_config_core: the config format (YAML reader, schema, rules, builders of the library
# handles), compiled once as position-independent code into a static library that the chute
# program (cli/) and libchute_config both link. Made whenever either is built.
if(CHUTE_WITH_CONFIG OR CHUTE_BUILD_CLI)
  find_package(PkgConfig QUIET)
  if(PKG_CONFIG_FOUND)
    pkg_check_modules(YAML QUIET IMPORTED_TARGET GLOBAL yaml-0.1)
  endif()
  if(TARGET PkgConfig::YAML)
    set(CHUTE_CONFIG_YAML PkgConfig::YAML)
  else()
    # No pkg-config file (some distributions): look for the header and library directly.
    find_path(YAML_INCLUDE_DIR yaml.h)
    find_library(YAML_LIBRARY yaml)
    if(NOT YAML_INCLUDE_DIR OR NOT YAML_LIBRARY)
      message(FATAL_ERROR "libyaml not found (needed by the config reader): on Debian, apt-get install -y libyaml-dev; "
                          "or configure with -DCHUTE_BUILD_CLI=OFF -DCHUTE_WITH_CONFIG=OFF")
    endif()
    add_library(chute_config_yaml INTERFACE)
    target_include_directories(chute_config_yaml INTERFACE ${YAML_INCLUDE_DIR})
    target_link_libraries(chute_config_yaml INTERFACE ${YAML_LIBRARY})
    set(CHUTE_CONFIG_YAML chute_config_yaml)
  endif()

  add_library(chute_config_core STATIC
    config.c
    config_set.c
    schema.c
    config_yaml.c
    config_value.c
    config_rules.c
    release_cfg.c
    canopy_cfg.c
    csvtable.c
    build.c
    geo.c
    weather_cfg.c
    weather_build.c
    weather_grib.c
    deploy_cfg.c
    deploy_build.c
    plan_cfg.c
    terrain_cfg.c
    terrain_gdal.c
    # Numbers in the C locale whatever the embedding application's (its own copy: libchute's
    # internal symbols are not exported).
    ${PROJECT_SOURCE_DIR}/lib/shared/numlocale.c)
  set_target_properties(chute_config_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # POSIX for open/fstat/read. CHUTE_EXPERIMENTAL: the case-P fixtures (the defaults are case P).
  target_compile_definitions(chute_config_core PUBLIC _POSIX_C_SOURCE=200809L CHUTE_EXPERIMENTAL)
  target_include_directories(chute_config_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/lib/shared)
  target_link_libraries(chute_config_core PUBLIC chute ${CHUTE_CONFIG_YAML} m)
  # GRIB2 profiles through the optional component (lib/grib), when this build has it.
  if(TARGET chute_grib)
    target_link_libraries(chute_config_core PUBLIC chute_grib)
    target_compile_definitions(chute_config_core PUBLIC CHUTE_CLI_HAVE_GRIB)
  endif()
  # GeoTIFF DEMs through the optional component (lib/gdal), when this build has it: loaded at
  # run time (dlopen) by the first terrain.geotiff, so that the tool (and libchute_config) does
  # not load GDAL's hundred libraries on every start (terrain_gdal.c).
  target_link_libraries(chute_config_core PUBLIC ${CMAKE_DL_LIBS})
  if(TARGET chute_gdal)
    target_compile_definitions(chute_config_core PUBLIC CHUTE_CLI_HAVE_GDAL
      CHUTE_CLI_GDAL_SONAME="libchute_gdal.so.1")
    add_dependencies(chute_config_core chute_gdal)
  endif()
endif()

if(NOT CHUTE_WITH_CONFIG)
  return()
endif()

set(CHUTE_CONFIG_MAP ${CMAKE_CURRENT_SOURCE_DIR}/chute_config.map)
add_library(chute_config SHARED config_api.c)
target_include_directories(chute_config PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(chute_config PUBLIC chute PRIVATE chute_config_core)
# INSTALL_RPATH $ORIGIN: the installed component finds libchute and libchute_grib beside it in
# any prefix, as bin/chute does through ../lib.
set_target_properties(chute_config PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 1 C_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN"
  LINK_DEPENDS ${CHUTE_CONFIG_MAP})
if(CHUTE_ABI_CHECK)
  target_compile_options(chute_config PRIVATE -g)
endif()
# Only chute_config_* leave the library: the tool's internals (config_*, schema_*, cv_*) are
# compiled into it from the static chute_config_core and stay local.
if(NOT APPLE)
  target_link_options(chute_config PRIVATE "LINKER:--version-script=${CHUTE_CONFIG_MAP}" "LINKER:--no-undefined")
endif()
add_library(chute::chute_config ALIAS chute_config)

install(TARGETS chute_config EXPORT chuteConfigComponentTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The header is <chute/config.h>, beside libchute's own; <chute_config.h> (one line that
# includes it) keeps the spelling of 1.0-1.2 working.
install(FILES chute/config.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/chute)
install(FILES chute_config.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT chuteConfigComponentTargets NAMESPACE chute:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chute)
# pkg-config: the GRIB2 component too when the config reader was built with it (profile.grib).
set(CHUTE_CONFIG_PC_PRIVATE "yaml-0.1")
if(TARGET chute_grib)
  set(CHUTE_CONFIG_PC_PRIVATE "yaml-0.1, chute-grib")
endif()
chute_install_pkgconfig(${PROJECT_SOURCE_DIR}/pkgconfig/chute-config.pc.in)
