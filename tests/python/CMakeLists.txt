# The Python package's tests (tests/python/test_*.py, one ctest each, named
# python.FILE): unittest test cases, run by pytest when the interpreter has it,
# else by unittest.  Where the package was not built (no Python 3 with numpy and
# pybind11, python/CMakeLists.txt) one test says so and is reported skipped.
file(GLOB ARISIM_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
if(NOT ARISIM_PYTHON_EXECUTABLE OR NOT TARGET arisim_python)
  add_test(NAME python.package COMMAND ${CMAKE_COMMAND} -E echo
           "SKIPPED: the arisim Python package is not built (no Python 3 with numpy and pybind11; docs/python.md)")
  set_tests_properties(python.package PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
  return()
endif()
execute_process(COMMAND ${ARISIM_PYTHON_EXECUTABLE} -c "import h5py" RESULT_VARIABLE _no_h5py OUTPUT_QUIET ERROR_QUIET)
execute_process(COMMAND ${ARISIM_PYTHON_EXECUTABLE} -m pytest --version RESULT_VARIABLE _no_pytest OUTPUT_QUIET ERROR_QUIET)
foreach(src ${ARISIM_PY_TESTS})
  get_filename_component(name ${src} NAME_WE)
  string(REGEX REPLACE "^test_" "" short ${name})
  if(_no_h5py)
    add_test(NAME python.${short} COMMAND ${CMAKE_COMMAND} -E echo
             "SKIPPED: ${ARISIM_PYTHON_EXECUTABLE} has no h5py (Debian: python3-h5py), which the tests read the command's files with")
    set_tests_properties(python.${short} PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED")
    continue()
  endif()
  if(_no_pytest)
    set(runner -m unittest -v ${name})
  else()
    set(runner -m pytest -q -p no:cacheprovider ${src})
  endif()
  add_test(NAME python.${short} COMMAND ${ARISIM_PYTHON_EXECUTABLE} ${runner} WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${short} PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${CMAKE_CURRENT_SOURCE_DIR};ARISIM_SOURCE_DIR=${PROJECT_SOURCE_DIR};ARISIM_BIN=$<TARGET_FILE:arisim>;MPLBACKEND=Agg")
endforeach()
