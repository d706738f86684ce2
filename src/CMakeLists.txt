# The SUNDIALS backend is its own shared library (stack-notes trap 2), built first.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/sundials/CMakeLists.txt)
  add_subdirectory(sundials)
endif()

# Everything a module may need: our headers, Simbody (with -UNDEBUG), Eigen,
# yaml-cpp, HDF5, nlohmann-json.
add_library(arisim_base INTERFACE)
target_include_directories(arisim_base INTERFACE
  ${PROJECT_SOURCE_DIR}/include ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(arisim_base INTERFACE
  arisim_simbody Eigen3::Eigen yaml-cpp hdf5::hdf5_cpp hdf5::hdf5 nlohmann_json::nlohmann_json)

# One static library per module folder under src/ (files globbed, so adding one
# needs no edit here), in dependency order: a module links those before it.
set(ARISIM_MODULES units json numeric elements aris orbit scenario io disturbance model integrate linear sim analysis study api)
set(ARISIM_MODULE_LIBS "")
foreach(mod ${ARISIM_MODULES})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${mod}/*.cpp)
  if(srcs)
    add_library(arisim_${mod} STATIC ${srcs})
    target_link_libraries(arisim_${mod} PUBLIC arisim_base ${ARISIM_MODULE_LIBS} PRIVATE arisim_warnings)
    if(TARGET arisim_sundials)
      target_link_libraries(arisim_${mod} PUBLIC arisim_sundials)
    endif()
    list(PREPEND ARISIM_MODULE_LIBS arisim_${mod})
    if(mod STREQUAL "numeric")
      target_link_libraries(arisim_numeric PRIVATE PkgConfig::FFTW3)
    endif()
  endif()
endforeach()
# MPI (optional): `arisim sweep` spreads its cases over ranks when launched by mpirun.
if(MPI_CXX_FOUND AND TARGET arisim_study)
  target_link_libraries(arisim_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(arisim_study PRIVATE ARISIM_MPI)
endif()
set(ARISIM_MODULE_LIBS ${ARISIM_MODULE_LIBS} PARENT_SCOPE)

add_library(arisim_core INTERFACE)
target_link_libraries(arisim_core INTERFACE ${ARISIM_MODULE_LIBS} arisim_base)

file(GLOB ARISIM_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(ARISIM_CLI_SOURCES)
  add_executable(arisim ${ARISIM_CLI_SOURCES})
  target_link_libraries(arisim PRIVATE arisim_core CLI11::CLI11 arisim_warnings)
  target_compile_definitions(arisim PRIVATE ARISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # The binary lives at build/arisim, where the README expects it.
  set_target_properties(arisim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
endif()

# The embedding façade for programs outside the simulator (include/arisim/arisim.hpp,
# docs/embedding.md): a program linking arisim_embed sees include/ and Eigen only;
# Simbody, SUNDIALS, HDF5 and yaml-cpp (and Simbody's -UNDEBUG) stay behind arisim_api.
if(TARGET arisim_api)
  add_library(arisim_embed INTERFACE)
  target_include_directories(arisim_embed INTERFACE ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(arisim_embed INTERFACE Eigen3::Eigen $<LINK_ONLY:arisim_api>)
endif()

# No upward includes (cmake/check_layering.cmake); the test is added once the
# top-level directory has enabled testing.
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL add_test NAME layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layering.cmake)
