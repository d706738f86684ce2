# The Python package arisim (docs/python.md): the compiled module
# arisim._arisim (bindings.cpp, the façade include/arisim/arisim.hpp bound
# with pybind11) and the pure-Python files of python/arisim/, both placed in
# build/python/arisim/ so that PYTHONPATH=build/python makes `import arisim` work.
# Built when a Python 3 interpreter with numpy and pybind11 is found; else a
# message says why not (the rest of the build does not need it).
#
# ARISIM_PYTHON: the interpreter to build for (default: the first of
# /usr/bin/python3 and the python3 on PATH that imports numpy and pybind11).
set(ARISIM_PYTHON "" CACHE FILEPATH "Python 3 interpreter for the arisim Python package (needs numpy, pybind11)")
set(_candidates ${ARISIM_PYTHON})
if(NOT ARISIM_PYTHON)
  find_program(_path_python3 python3 NO_CACHE)
  set(_candidates /usr/bin/python3 ${_path_python3})
endif()
set(ARISIM_PYTHON_FOUND "")
foreach(py ${_candidates})
  if(EXISTS ${py})
    execute_process(COMMAND ${py} -c "import numpy, pybind11; print(pybind11.get_cmake_dir())"
                    RESULT_VARIABLE _rc OUTPUT_VARIABLE _pybind11_dir ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(_rc EQUAL 0)
      set(ARISIM_PYTHON_FOUND ${py})
      break()
    endif()
  endif()
endforeach()
if(NOT ARISIM_PYTHON_FOUND)
  message(STATUS "arisim Python package: not built (no Python 3 with numpy and pybind11 among: ${_candidates}; "
                 "Debian: apt-get install python3-dev python3-numpy python3-pybind11 pybind11-dev)")
  return()
endif()
set(Python3_EXECUTABLE ${ARISIM_PYTHON_FOUND})
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG HINTS ${_pybind11_dir})
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "arisim Python package: not built (${ARISIM_PYTHON_FOUND}: Python headers or pybind11's CMake "
                 "files missing; Debian: apt-get install python3-dev pybind11-dev)")
  return()
endif()
message(STATUS "arisim Python package: for ${ARISIM_PYTHON_FOUND} (Python ${Python3_VERSION}) into ${PROJECT_BINARY_DIR}/python/arisim")
set(ARISIM_PYTHON_EXECUTABLE ${ARISIM_PYTHON_FOUND} CACHE INTERNAL "the interpreter the Python package is built for")

set(_pkg_out ${PROJECT_BINARY_DIR}/python/arisim)
# NO_EXTRAS: no link-time optimisation (slow over the static libraries, no gain at the call boundary)
pybind11_add_module(arisim_python MODULE NO_EXTRAS bindings.cpp)
target_link_libraries(arisim_python PRIVATE arisim_embed arisim_warnings)
set_target_properties(arisim_python PROPERTIES OUTPUT_NAME _arisim LIBRARY_OUTPUT_DIRECTORY ${_pkg_out})

# every python/arisim/*.py, copied at build time (so edits reach the build)
file(GLOB _py_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/arisim/*.py)
set(_py_outputs "")
foreach(src ${_py_sources})
  get_filename_component(name ${src} NAME)
  add_custom_command(OUTPUT ${_pkg_out}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${src} ${_pkg_out}/${name}
                     DEPENDS ${src} COMMENT "python/arisim/${name}" VERBATIM)
  list(APPEND _py_outputs ${_pkg_out}/${name})
endforeach()
add_custom_target(arisim_python_files ALL DEPENDS ${_py_outputs})
add_dependencies(arisim_python arisim_python_files)
