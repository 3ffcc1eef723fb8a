# The core library: plain C11, libc + libm + pthreads only.
set(CHUTE_SOURCES
  status.c
  params.c
  random.c
  table.c
  atmosphere.c
  canopy.c
  canopy_csv.c
  payload.c
  network.c
  confluence.c
  wind.c
  sim.c
  sim_state.c
  sim_rhs.c
  sim_modes.c
  sim_step.c
  sim_events.c
  sim_run.c
  pointmass.c
  pointmass_ode.c
  pointmass_peaks.c
  stages.c
  inflation.c
  stable_step.c
  peaks.c
  cases.c
  mc.c
  mc_io.c
  mc_sample.c
  mc_step.c
  mc_seeds.c
  sensitivity.c
  stats.c
  units.c
  profile.c
  profile_csv.c
  plausible.c
  levels.c
  numlocale.c
  sounding.c
  atmosphere_day.c
  perturb.c
  turbulence.c
  mc_ensemble.c
  terrain.c
  geodesy.c
)
find_package(Threads REQUIRED)
configure_file(${PROJECT_SOURCE_DIR}/include/chute/version.h.in ${PROJECT_BINARY_DIR}/include/chute/version.h @ONLY)

set(CHUTE_MAP ${CMAKE_CURRENT_SOURCE_DIR}/chute.map)

function(chute_configure_library target)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  set_target_properties(${target} PROPERTIES C_VISIBILITY_PRESET hidden OUTPUT_NAME chute)
  target_link_libraries(${target} PRIVATE Threads::Threads m)
endfunction()

# Objects compiled once with -fPIC for both libraries.
add_library(chute_objects OBJECT ${CHUTE_SOURCES})
set_target_properties(chute_objects PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
target_include_directories(chute_objects PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include
  ${CMAKE_CURRENT_SOURCE_DIR})
if(CHUTE_ABI_CHECK)
  # DWARF for abidiff (tests/abi/check_abidiff.sh, tools/abi-baseline.sh). -g does not
  # change the generated code (GCC's -fcompare-debug exists to check exactly that), so the
  # library under test computes what a build without it computes, to the bit.
  target_compile_options(chute_objects PRIVATE -g)
endif()

add_library(chute SHARED $<TARGET_OBJECTS:chute_objects>)
chute_configure_library(chute)
set_target_properties(chute PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${CHUTE_SOVERSION}
  LINK_DEPENDS ${CHUTE_MAP})
# Symbol versions: every exported function is named in chute.map under the node of the
# release that added it (docs/api.md, "Versioning"); everything else is local. Mach-O linkers
# have no version scripts: there the hidden visibility alone keeps the internals private.
if(NOT APPLE)
  target_link_options(chute PRIVATE "LINKER:--version-script=${CHUTE_MAP}" "LINKER:--no-undefined")
endif()

add_library(chute_static STATIC $<TARGET_OBJECTS:chute_objects>)
chute_configure_library(chute_static)
target_link_libraries(chute_static INTERFACE Threads::Threads m)

add_library(chute::chute ALIAS chute)
add_library(chute::chute_static ALIAS chute_static)

install(TARGETS chute chute_static EXPORT chuteTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/chute DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_BINARY_DIR}/include/chute/version.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/chute)
add_subdirectory(grib)
add_subdirectory(config)
set(CHUTE_WITH_CONFIG ${CHUTE_WITH_CONFIG} PARENT_SCOPE)
