# The config format (YAML reader, schema, rules, builders of the library handles): one set of
# sources compiled once, as position-independent code, into the static library
# chute_config_core, which the `chute` program (cli/) and the shared component libchute_config
# (lib/config/) both link, so there is one implementation of the format.
# Included from lib/config/CMakeLists.txt and cli/CMakeLists.txt; the first one defines it.
if(TARGET chute_config_core)
  return()
endif()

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

set(chute_cli_dir ${PROJECT_SOURCE_DIR}/cli)
add_library(chute_config_core STATIC
  ${chute_cli_dir}/config.c
  ${chute_cli_dir}/config_set.c
  ${chute_cli_dir}/schema.c
  ${chute_cli_dir}/config_yaml.c
  ${chute_cli_dir}/config_value.c
  ${chute_cli_dir}/config_rules.c
  ${chute_cli_dir}/release_cfg.c
  ${chute_cli_dir}/canopy_cfg.c
  ${chute_cli_dir}/csvtable.c
  ${chute_cli_dir}/build.c
  ${chute_cli_dir}/geo.c
  ${chute_cli_dir}/weather_cfg.c
  ${chute_cli_dir}/weather_build.c
  ${chute_cli_dir}/weather_grib.c
  ${chute_cli_dir}/deploy_cfg.c
  ${chute_cli_dir}/deploy_build.c
  ${chute_cli_dir}/plan_cfg.c
  ${chute_cli_dir}/terrain_cfg.c
  ${chute_cli_dir}/terrain_gdal.c
  # Numbers in the C locale whatever the embedding application's (its own copy: libchute's
  # internal symbols are not exported).
  ${PROJECT_SOURCE_DIR}/lib/numlocale.c)
set_target_properties(chute_config_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
# POSIX for open/fstat/read. CHUTE_EXPERIMENTAL: the case-P fixtures (the defaults are case P).
target_compile_definitions(chute_config_core PUBLIC _POSIX_C_SOURCE=200809L CHUTE_EXPERIMENTAL)
target_include_directories(chute_config_core PUBLIC ${chute_cli_dir})
target_link_libraries(chute_config_core PUBLIC chute ${CHUTE_CONFIG_YAML} m)
# GRIB2 profiles through the optional component (lib/grib), when this build has it.
if(TARGET chute_grib)
  target_link_libraries(chute_config_core PUBLIC chute_grib)
  target_compile_definitions(chute_config_core PUBLIC CHUTE_CLI_HAVE_GRIB)
endif()
# GeoTIFF DEMs through the optional component (lib/gdal), when this build has it: loaded at
# run time (dlopen) by the first terrain.geotiff, so that the tool (and libchute_config) does
# not load GDAL's hundred libraries on every start (cli/terrain_gdal.c).
target_link_libraries(chute_config_core PUBLIC ${CMAKE_DL_LIBS})
if(TARGET chute_gdal)
  target_compile_definitions(chute_config_core PUBLIC CHUTE_CLI_HAVE_GDAL
    CHUTE_CLI_GDAL_SONAME="libchute_gdal.so.1")
  add_dependencies(chute_config_core chute_gdal)
endif()
