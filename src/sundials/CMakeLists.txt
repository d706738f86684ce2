# arisim_sundials: the SUNDIALS 6 backend (CVODE, ARKODE) as its own SHARED
# library, isolated from Simbody (stack-notes trap 2).
#
# libSimTKmath contains CPodes, an old SUNDIALS fork, and exports ~100 C
# functions under SUNDIALS 6's names (N_V*, Dense*, Band*).  If SUNDIALS'
# own symbols were visible in the same process, whichever library loads
# second would bind to the other's incompatible copies.  So this library
#   * links SUNDIALS' static PIC archives (never libsundials_*.so),
#   * is compiled with hidden visibility and exports only arisim's C++ API
#     (ARISIM_SUNDIALS_API in include/arisim/integrate/ode_solver.hpp),
#   * links with --exclude-libs,ALL (the archives' symbols become local),
#     -Bsymbolic (our own references bind inside the library) and a version
#     script (exports.map: only arisim::* is global),
#   * must never include Simbody headers or link Simbody.
# check_exports.cmake verifies the result with `nm -D` (ctest
# sundials_exports) and the gtest SundialsIsolation.* checks it at run time.

if(NOT SUNDIALS_FOUND)
  message(WARNING "SUNDIALS not found: arisim_sundials (CVODE/ARKODE) is not built")
  return()
endif()

set(ARISIM_SUNDIALS_COMPONENTS
  SUNDIALS::cvode_static SUNDIALS::arkode_static SUNDIALS::nvecserial_static
  SUNDIALS::sunlinsoldense_static SUNDIALS::sunmatrixdense_static)
foreach(t ${ARISIM_SUNDIALS_COMPONENTS})
  if(NOT TARGET ${t})
    message(FATAL_ERROR "arisim_sundials needs ${t} (static PIC SUNDIALS archive); "
                        "see /usr/lib/x86_64-linux-gnu/cmake/sundials/")
  endif()
endforeach()

# Debian's SUNDIALS 6.4 export makes sunlinsoldense_static link
# sunmatrixdense_shared.  With --as-needed (GCC's default here) the shared
# library is dropped, but a sanitizer link turns --as-needed off, and loading
# libsundials_sunmatrixdense.so would bring SUNDIALS' global symbols, the ones
# that clash with Simbody's CPodes, back into the process: link the archive.
set_property(TARGET SUNDIALS::sunlinsoldense_static PROPERTY
  INTERFACE_LINK_LIBRARIES "$<LINK_ONLY:-lm>;SUNDIALS::sunmatrixdense_static")

file(GLOB ARISIM_SUNDIALS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(arisim_sundials SHARED ${ARISIM_SUNDIALS_SOURCES})
target_include_directories(arisim_sundials PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(arisim_sundials PRIVATE ${ARISIM_SUNDIALS_COMPONENTS} Eigen3::Eigen arisim_warnings)
# SUNDIALS_STATIC_DEFINE: SUNDIALS' headers then do not mark its API
# visibility("default") inside this library.
target_compile_definitions(arisim_sundials PRIVATE SUNDIALS_STATIC_DEFINE EIGEN_NO_DEBUG)
target_compile_options(arisim_sundials PRIVATE -fvisibility=hidden)
target_link_options(arisim_sundials PRIVATE
  -Wl,--exclude-libs,ALL -Wl,-Bsymbolic -Wl,--no-undefined
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
set_property(TARGET arisim_sundials APPEND PROPERTY
  LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/exports.map)
set_target_properties(arisim_sundials PROPERTIES
  CXX_VISIBILITY_PRESET hidden
  C_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  # Next to nothing else, in build/lib; the build-tree RPATH of every
  # executable linking it (build/arisim, tests) points here.
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})

# ---- tests ---------------------------------------------------------------
# tests/CMakeLists.txt (processed after src/) creates test_sundials from
# tests/sundials/*.cpp and links it to arisim_sundials only, because a target
# of that name exists.  The trap test also runs Simbody's CPodes in the same
# process, so it needs Simbody (with -UNDEBUG, via arisim_simbody) too; add
# that once the test target exists, at the end of the top-level directory.
function(arisim_sundials_finish_tests)
  find_program(ARISIM_NM NAMES nm)
  if(TARGET test_sundials)
    target_link_libraries(test_sundials PRIVATE arisim_simbody)
    target_compile_definitions(test_sundials PRIVATE
      ARISIM_SUNDIALS_LIB="$<TARGET_FILE:arisim_sundials>"
      ARISIM_NM="${ARISIM_NM}")
    # The same tests with the load order reversed: libSimTK* come first in
    # DT_NEEDED, so Simbody's CPodes symbols are loaded before our library.
    # (test_sundials has libarisim_sundials.so first.)  Trap 2 breaks
    # "whichever loads second", so both orders are run.
    file(GLOB _srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/sundials/*.cpp)
    add_executable(test_sundials_simbody_first ${_srcs})
    target_link_libraries(test_sundials_simbody_first PRIVATE
      arisim_simbody arisim_sundials GTest::gtest_main arisim_warnings)
    # CMake orders the link line itself (arisim_sundials first), so name the
    # SimTK libraries again in the link options, which precede the objects
    # (with --no-as-needed: GCC 12 on Debian links --as-needed, which would
    # drop them there, before any object refers to them).
    target_link_options(test_sundials_simbody_first PRIVATE -Wl,--no-as-needed
      $<TARGET_FILE:SimTKcommon> $<TARGET_FILE:SimTKmath> $<TARGET_FILE:SimTKsimbody>
      -Wl,--as-needed)
    target_compile_definitions(test_sundials_simbody_first PRIVATE
      ARISIM_SUNDIALS_LIB="$<TARGET_FILE:arisim_sundials>"
      ARISIM_NM="${ARISIM_NM}" ARISIM_SIMBODY_FIRST=1)
    set_target_properties(test_sundials_simbody_first PROPERTIES
      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    add_test(NAME sundials_simbody_first
      COMMAND test_sundials_simbody_first --gtest_filter=SundialsTrap.*:SundialsIsolation.*)
  endif()
  if(ARISIM_NM)
    add_test(NAME sundials_exports
      COMMAND ${CMAKE_COMMAND} -DNM=${ARISIM_NM} -DLIB=$<TARGET_FILE:arisim_sundials>
              -P ${PROJECT_SOURCE_DIR}/src/sundials/check_exports.cmake)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL arisim_sundials_finish_tests)
