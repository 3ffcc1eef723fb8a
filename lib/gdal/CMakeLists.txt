# libchute_gdal: DEM rasters (GeoTIFF ...) for the terrain through GDAL, an optional
# component (docs/api.md). Built when GDAL is found (Debian: libgdal-dev; tools/deps.sh
# installs it with CHUTE_DEPS_GDAL=1); the core library never depends on it.
# CHUTE_WITH_GDAL: AUTO (default), ON (required), OFF.
set(CHUTE_WITH_GDAL AUTO CACHE STRING "Build the DEM component libchute_gdal: AUTO (if GDAL is found), ON, OFF")
set_property(CACHE CHUTE_WITH_GDAL PROPERTY STRINGS AUTO ON OFF)
set(chute_have_gdal OFF)
if(NOT CHUTE_WITH_GDAL STREQUAL "OFF")
  # The header and the library directly (Debian puts gdal.h under include/gdal).
  find_path(GDAL_C_INCLUDE_DIR gdal.h PATH_SUFFIXES gdal)
  find_library(GDAL_C_LIBRARY NAMES gdal gdal_i)
  if(GDAL_C_INCLUDE_DIR AND GDAL_C_LIBRARY)
    set(chute_have_gdal ON)
  endif()
endif()
chute_resolve_auto(CHUTE_WITH_GDAL ${chute_have_gdal} "GDAL (GeoTIFF and other DEM rasters)"
  "libchute_gdal is not built and terrain.geotiff is refused" "On Debian: apt-get install -y libgdal-dev")
if(NOT CHUTE_WITH_GDAL)
  return()
endif()

add_library(chute_gdal SHARED gdal.c)
target_include_directories(chute_gdal PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(chute_gdal PRIVATE ${GDAL_C_INCLUDE_DIR})
target_link_libraries(chute_gdal PUBLIC chute PRIVATE ${GDAL_C_LIBRARY} m)
# INSTALL_RPATH $ORIGIN: the installed component finds libchute beside it in any prefix.
# Beside libchute in the build tree as when installed: the chute tool loads it at run time
# (dlopen, only for terrain.geotiff) through the run path that finds libchute.
set_target_properties(chute_gdal PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib)
set_target_properties(chute_gdal PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 1 C_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN"
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/chute_gdal.map)
if(NOT APPLE)
  target_link_options(chute_gdal PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/chute_gdal.map")
endif()
add_library(chute::chute_gdal ALIAS chute_gdal)

install(TARGETS chute_gdal EXPORT chuteGdalTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(FILES chute/gdal.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/chute)
install(EXPORT chuteGdalTargets NAMESPACE chute:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chute)
chute_install_pkgconfig(${PROJECT_SOURCE_DIR}/pkgconfig/chute-gdal.pc.in)
