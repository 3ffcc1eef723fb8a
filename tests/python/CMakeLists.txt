# The Python package's pytest suite (python/, docs/python.md) as one ctest test, against the
# libchute.so.1 (and chute program) of this build. It needs an interpreter that imports numpy
# and pytest: CHUTE_PYTHON if given, else Debian's /usr/bin/python3 (where apt installs
# python3-numpy and python3-pytest; a pyenv or venv python3 first on PATH usually lacks
# them), else the python3 CMake finds. Without one the test is registered as skipped (exit
# 77) and says how to get one: tools/deps.sh with CHUTE_DEPS_PYTHON=1.
set(CHUTE_PYTHON "" CACHE FILEPATH "Python interpreter for the Python package tests (needs numpy and pytest)")
set(chute_py_candidates ${CHUTE_PYTHON})
if(NOT CHUTE_PYTHON)
  if(EXISTS /usr/bin/python3)
    list(APPEND chute_py_candidates /usr/bin/python3)
  endif()
  find_package(Python3 QUIET COMPONENTS Interpreter)
  if(Python3_EXECUTABLE)
    list(APPEND chute_py_candidates ${Python3_EXECUTABLE})
  endif()
endif()
set(chute_py "")
foreach(cand ${chute_py_candidates})
  execute_process(COMMAND ${cand} -c "import numpy, pytest" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(rc EQUAL 0)
    set(chute_py ${cand})
    break()
  endif()
endforeach()

# A sanitizer build's libchute needs its runtime loaded first: under ASan (GCC) the
# interpreter gets libasan and libubsan preloaded, leak reports off (the interpreter's own
# allocations at exit are not libchute's), and CHUTE_SANITIZED=1 tells the leak test that
# malloc statistics and RSS mean nothing there (ASan's quarantine holds freed blocks); ASan
# itself then checks the binding for double frees and use after free. Under TSan the test is
# skipped: TSan cannot be preloaded into an uninstrumented interpreter reliably.
set(chute_py_skip "")
set(chute_py_san_env "")
if(CHUTE_SANITIZE_THREAD)
  set(chute_py_skip "the TSan build's libchute cannot be loaded into an uninstrumented python3")
elseif(CHUTE_SANITIZE)
  if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libasan.so OUTPUT_VARIABLE chute_asan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_C_COMPILER} -print-file-name=libubsan.so OUTPUT_VARIABLE chute_ubsan
                    OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(chute_py_san_env "LD_PRELOAD=${chute_asan} ${chute_ubsan}" ASAN_OPTIONS=detect_leaks=0 CHUTE_SANITIZED=1)
  else()
    set(chute_py_skip "a non-GCC sanitizer build (its runtime is not preloaded into python3)")
  endif()
endif()

if(chute_py AND NOT chute_py_skip)
  message(STATUS "Python package tests: ${chute_py}")
  set(chute_py_env CHUTE_LIBRARY=$<TARGET_SONAME_FILE:chute> PYTHONPATH=${PROJECT_SOURCE_DIR}/python
      MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1 ${chute_py_san_env})
  if(TARGET chute_cli)
    list(APPEND chute_py_env CHUTE_CLI=$<TARGET_FILE:chute_cli>)
  endif()
  # libchute_config (issue 13, lib/config) when this tree builds it as a shared library:
  # chute.load_config's tests then run (the package also looks beside libchute and in its
  # config/ subdirectory); without it they are skipped, saying so.
  if(TARGET chute_config)
    get_target_property(chute_cfg_type chute_config TYPE)
    if(chute_cfg_type STREQUAL "SHARED_LIBRARY")
      list(APPEND chute_py_env CHUTE_CONFIG_LIBRARY=$<TARGET_SONAME_FILE:chute_config>)
    endif()
  endif()
  add_test(NAME python_pytest
    COMMAND ${CMAKE_COMMAND} -E env ${chute_py_env}
            ${chute_py} -m pytest -q -rs -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_pytest PROPERTIES TIMEOUT 300)
  # cmake --install of this build to a temporary prefix, then the installed package alone in
  # a clean environment (install_check.py); needs the package installed (CHUTE_INSTALL_PYTHON)
  # and, as it builds nothing, a complete build (ctest runs after cmake --build).
  if(CHUTE_INSTALL_PYTHON AND NOT chute_py_san_env)
    set(chute_inst_cfg "")
    if(TARGET chute_config)
      get_target_property(chute_cfg_type chute_config TYPE)
      if(chute_cfg_type STREQUAL "SHARED_LIBRARY")
        set(chute_inst_cfg config)
      endif()
    endif()
    add_test(NAME python_install
      COMMAND ${chute_py} ${CMAKE_CURRENT_SOURCE_DIR}/install_check.py ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
              ${PROJECT_SOURCE_DIR} ${CHUTE_PYTHON_INSTALL_DIR} ${chute_inst_cfg})
    # it shares the build directory's install_manifest.txt with the abi_*install tests
    set_tests_properties(python_install PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS abi
                         RESOURCE_LOCK chute_install_manifest)
    # The wheel (tools/build-wheel.py, from a cmake --install of this build) installed alone
    # into a fresh venv, then the docs/python.md examples run from it (wheel_check.py);
    # skipped where python3-venv or pip is missing. About 25 s.
    add_test(NAME python_wheel
      COMMAND ${chute_py} ${CMAKE_CURRENT_SOURCE_DIR}/wheel_check.py ${chute_py} ${CMAKE_COMMAND} ${PROJECT_BINARY_DIR}
              ${PROJECT_SOURCE_DIR} ${chute_inst_cfg})
    set_tests_properties(python_wheel PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 RESOURCE_LOCK chute_install_manifest)
  endif()
elseif(chute_py_skip)
  add_test(NAME python_pytest COMMAND sh -c "echo 'python_pytest skipped: ${chute_py_skip}'; exit 77")
  set_tests_properties(python_pytest PROPERTIES SKIP_RETURN_CODE 77)
else()
  message(WARNING "No Python interpreter with numpy and pytest (tried: ${chute_py_candidates}): the test "
                  "python_pytest is skipped. On Debian: CHUTE_DEPS_PYTHON=1 tools/deps.sh, or -DCHUTE_PYTHON=...")
  add_test(NAME python_pytest COMMAND sh -c
    "echo 'python_pytest skipped: no interpreter with numpy and pytest (CHUTE_DEPS_PYTHON=1 tools/deps.sh)'; exit 77")
  set_tests_properties(python_pytest PROPERTIES SKIP_RETURN_CODE 77)
endif()
