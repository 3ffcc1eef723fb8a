# libchute_grib: GRIB2 forecasts through ecCodes, an optional component (docs/api.md). Built
# when ecCodes is found (Debian: libeccodes-dev; tools/deps.sh installs it); the core
# library never depends on it. CHUTE_WITH_GRIB: AUTO (default), ON (required), OFF.
set(CHUTE_WITH_GRIB AUTO CACHE STRING "Build the GRIB2 component libchute_grib: AUTO (if ecCodes is found), ON, OFF")
set_property(CACHE CHUTE_WITH_GRIB PROPERTY STRINGS AUTO ON OFF)
set(chute_have_eccodes OFF)
if(NOT CHUTE_WITH_GRIB STREQUAL "OFF")
  # The header and the library directly: Debian's eccodes.pc points its include directory
  # at a path that does not exist (${pcfiledir}/../../include).
  find_path(ECCODES_INCLUDE_DIR eccodes.h)
  find_library(ECCODES_LIBRARY eccodes)
  if(ECCODES_INCLUDE_DIR AND ECCODES_LIBRARY)
    set(chute_have_eccodes ON)
  endif()
endif()
chute_resolve_auto(CHUTE_WITH_GRIB ${chute_have_eccodes} "ecCodes (GRIB2 decoding)"
  "libchute_grib is not built and GRIB2 profiles are refused" "On Debian: apt-get install -y libeccodes-dev")
if(NOT CHUTE_WITH_GRIB)
  return()
endif()

# numlocale.c: its own copy of the C-locale number formatting (libchute's is not exported).
add_library(chute_grib SHARED grib.c grib_field.c grib_check.c ${PROJECT_SOURCE_DIR}/lib/shared/numlocale.c)
target_include_directories(chute_grib PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(chute_grib PRIVATE ${ECCODES_INCLUDE_DIR} ${PROJECT_SOURCE_DIR}/lib/shared)
target_link_libraries(chute_grib PUBLIC chute PRIVATE ${ECCODES_LIBRARY} m)
# INSTALL_RPATH $ORIGIN: the installed component finds libchute beside it in any prefix.
set_target_properties(chute_grib PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION 1 C_VISIBILITY_PRESET hidden INSTALL_RPATH "$ORIGIN"
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/chute_grib.map)
if(NOT APPLE)
  target_link_options(chute_grib PRIVATE "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/chute_grib.map")
endif()
add_library(chute::chute_grib ALIAS chute_grib)

install(TARGETS chute_grib EXPORT chuteGribTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
# The header is <chute/grib.h>, beside libchute's own; <chute_grib.h> (one line that
# includes it) keeps the spelling of 1.0-1.2 working.
install(FILES chute/grib.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/chute)
install(FILES chute_grib.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT chuteGribTargets NAMESPACE chute:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chute)
chute_install_pkgconfig(${PROJECT_SOURCE_DIR}/pkgconfig/chute-grib.pc.in)
