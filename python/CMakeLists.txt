# The `pcsd` Python module (pybind11 against Debian's python3 and python3-numpy), built as
# build/python/pcsd*.so: PYTHONPATH=build/python python3 -c "import pcsd".
# FindPython (not pybind11's older FindPythonLibsNew) so that -DPython3_EXECUTABLE picks the interpreter.
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 REQUIRED CONFIG)
# NO_EXTRAS: no LTO, which only slowed the link; the module calls into the same static libraries as the CLI.
pybind11_add_module(pcsd_python NO_EXTRAS module.cpp python_laplacian.cpp)
target_link_libraries(pcsd_python PRIVATE pcsd::pipeline pcsd::metrics pcsd::experiments)
pcsd_set_warnings(pcsd_python)
target_compile_definitions(pcsd_python PRIVATE PCSD_VERSION="${PROJECT_VERSION}")
set_target_properties(pcsd_python PROPERTIES OUTPUT_NAME pcsd LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)

if(PCSD_BUILD_TESTS AND BUILD_TESTING)
  # tests/python with Debian's python3-pytest, against this build's module and CLI (no bytecode or
  # pytest cache written into the source tree).
  set(env "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;PCSD_CLI=$<TARGET_FILE:pcsd>;PCSD_SOURCE=${PROJECT_SOURCE_DIR}")
  add_test(NAME python_binding
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python)
  set_tests_properties(python_binding PROPERTIES ENVIRONMENT "${env}")
  # The example end to end, where matplotlib is there to plot (scripts/setup.sh --with-baselines).
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import matplotlib" RESULT_VARIABLE no_matplotlib OUTPUT_QUIET ERROR_QUIET)
  if(no_matplotlib EQUAL 0)
    add_test(NAME python_example
             COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/denoise_mesh.py
                     ${PROJECT_SOURCE_DIR}/data/meshes/hand.off --output ${CMAKE_BINARY_DIR}/python/example.png)
    set_tests_properties(python_example PROPERTIES ENVIRONMENT "${env}")
  endif()
endif()
