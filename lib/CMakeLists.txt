# The core library: plain C11, libc + libm + pthreads only. It is the union of the component
# object libraries, one per folder, each made by chute_component(): a component sees its own
# headers, those of the components it names (all below it), lib/shared, the public API
# (include/) and the generated headers, nothing else, so that an include pointing up the
# stack fails to compile. Bottom to top: base -> model -> io, solve -> sim -> mc -> plan.
find_package(Threads REQUIRED)
configure_file(${PROJECT_SOURCE_DIR}/include/chute/version.h.in ${PROJECT_BINARY_DIR}/include/chute/version.h @ONLY)

set(CHUTE_MAP ${CMAKE_CURRENT_SOURCE_DIR}/chute.map)

function(chute_configure_library target)
  target_include_directories(${target}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES C_VISIBILITY_PRESET hidden OUTPUT_NAME chute)
  target_link_libraries(${target} PRIVATE Threads::Threads m)
endfunction()

# Every component's objects compiled once with -fPIC for both libraries.
# chute_component(NAME SOURCES files... USES lower components...): the object library
# chute_NAME of the folder lib/NAME.
function(chute_component name)
  cmake_parse_arguments(C "" "" "SOURCES;USES" ${ARGN})
  add_library(chute_${name} OBJECT ${C_SOURCES})
  set_target_properties(chute_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON C_VISIBILITY_PRESET hidden)
  set(dirs ${CMAKE_CURRENT_SOURCE_DIR})
  foreach(lower ${C_USES})
    list(APPEND dirs ${PROJECT_SOURCE_DIR}/lib/${lower})
  endforeach()
  target_include_directories(chute_${name} PRIVATE ${dirs} ${PROJECT_SOURCE_DIR}/lib/shared
    ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/include)
  if(CHUTE_ABI_CHECK)
    # DWARF for abidiff (tests/abi/check_abidiff.sh, tools/abi-baseline.sh). -g does not
    # change the generated code (GCC's -fcompare-debug exists to check exactly that), so the
    # library under test computes what a build without it computes, to the bit.
    target_compile_options(chute_${name} PRIVATE -g)
  endif()
  set_property(GLOBAL APPEND PROPERTY CHUTE_COMPONENTS chute_${name})
endfunction()

# lib/shared first: libchute's own copy of the sources compiled into several binaries.
foreach(c shared base model io solve sim mc plan)
  add_subdirectory(${c})
endforeach()
# Every component folder, for the unit tests: they reach internal functions of all of them.
set(CHUTE_INTERNAL_INCLUDE_DIRS "")
foreach(c shared base model io solve sim mc plan)
  list(APPEND CHUTE_INTERNAL_INCLUDE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/${c})
endforeach()
set(CHUTE_INTERNAL_INCLUDE_DIRS ${CHUTE_INTERNAL_INCLUDE_DIRS} PARENT_SCOPE)
get_property(chute_components GLOBAL PROPERTY CHUTE_COMPONENTS)
set(chute_objects "")
foreach(c ${chute_components})
  list(APPEND chute_objects $<TARGET_OBJECTS:${c}>)
endforeach()

add_library(chute SHARED ${chute_objects})
chute_configure_library(chute)
set_target_properties(chute PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${CHUTE_SOVERSION}
  LINK_DEPENDS ${CHUTE_MAP})
# Symbol versions: every exported function is named in chute.map under the node of the
# release that added it (docs/api.md, "Versioning"); everything else is local. Mach-O linkers
# have no version scripts: there the hidden visibility alone keeps the internals private.
if(NOT APPLE)
  target_link_options(chute PRIVATE "LINKER:--version-script=${CHUTE_MAP}" "LINKER:--no-undefined")
endif()

add_library(chute_static STATIC ${chute_objects})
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
add_subdirectory(gdal)
add_subdirectory(config)
set(CHUTE_WITH_CONFIG ${CHUTE_WITH_CONFIG} PARENT_SCOPE)
