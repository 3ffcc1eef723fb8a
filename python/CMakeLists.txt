# Installs the Python package chute (pure Python over libchute.so.1; docs/python.md,
# "Installing"). CHUTE_PYTHON_INSTALL_DIR, relative to the install prefix unless absolute,
# defaults to the directory Debian's python3 searches under that prefix:
# lib/python3.X/dist-packages (site-packages for a non-Debian interpreter). The installed
# copy also records where libchute.so.1 was installed (chute/_paths.py), relative to the
# package's own directory (../../.. for prefix/lib), so that it loads that library even
# before ldconfig has run, and still after the prefix is moved; CHUTE_LIBRARY overrides it.
option(CHUTE_INSTALL_PYTHON "Install the Python package chute with cmake --install" ON)
if(NOT CHUTE_INSTALL_PYTHON)
  return()
endif()
set(chute_pyi_candidates ${CHUTE_PYTHON})
if(EXISTS /usr/bin/python3)
  list(APPEND chute_pyi_candidates /usr/bin/python3)
endif()
find_package(Python3 QUIET COMPONENTS Interpreter)
if(Python3_EXECUTABLE)
  list(APPEND chute_pyi_candidates ${Python3_EXECUTABLE})
endif()
set(chute_py_default_dir "")
set(chute_wheel_python "")
foreach(cand ${chute_pyi_candidates})
  execute_process(COMMAND ${cand} -c
    "import sys, sysconfig; print('lib/python%d.%d/%s' % (sys.version_info[0], sys.version_info[1], 'dist-packages' if 'dist-packages' in sysconfig.get_path('purelib') else 'site-packages'))"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND out)
    set(chute_py_default_dir ${out})
    set(chute_wheel_python ${cand})
    break()
  endif()
endforeach()
if(NOT chute_py_default_dir)
  set(chute_py_default_dir lib/python3/dist-packages)
endif()
set(CHUTE_PYTHON_INSTALL_DIR ${chute_py_default_dir} CACHE PATH
    "Where cmake --install puts the Python package chute (relative to the prefix unless absolute)")
install(DIRECTORY chute DESTINATION ${CHUTE_PYTHON_INSTALL_DIR} PATTERN __pycache__ EXCLUDE PATTERN "*.pyc" EXCLUDE)
set(chute_soname libchute.so.${CHUTE_SOVERSION})
install(CODE "
  set(pydir \"${CHUTE_PYTHON_INSTALL_DIR}\")
  if(NOT IS_ABSOLUTE \"\${pydir}\")
    set(pydir \"\${CMAKE_INSTALL_PREFIX}/\${pydir}\")
  endif()
  set(libdir \"${CMAKE_INSTALL_LIBDIR}\")
  if(NOT IS_ABSOLUTE \"\${libdir}\")
    set(libdir \"\${CMAKE_INSTALL_PREFIX}/\${libdir}\")
  endif()
  file(RELATIVE_PATH rel \"\${pydir}/chute\" \"\${libdir}\")
  if(NOT rel)
    set(rel .)
  endif()
  file(WRITE \"\$ENV{DESTDIR}\${pydir}/chute/_paths.py\"
    \"# Written by cmake --install: where ${chute_soname} was installed with this package,\\n# relative to this file's directory (so that a moved prefix still finds it).\\nLIBDIR = '\${rel}'\\n\")
")
# cmake --build build --target chute_wheel: build/python/dist/chute-<version>-py3-none-<platform>.whl,
# the package with libchute (and libchute_config, libchute_grib when built) in chute/_libs
# (tools/build-wheel.py; docs/python.md, "Installing").
if(chute_wheel_python)
  add_custom_target(chute_wheel
    COMMAND ${chute_wheel_python} ${PROJECT_SOURCE_DIR}/tools/build-wheel.py --cmake ${CMAKE_COMMAND}
            --out ${PROJECT_BINARY_DIR}/python/dist ${PROJECT_BINARY_DIR}
    COMMENT "Building the Python wheel with the libraries of this build"
    VERBATIM)
endif()
