# libFuzzer targets (clang only; configured with -DARISIM_FUZZ=ON, see
# scripts/fuzz.sh).  The code under test is built with -fsanitize=fuzzer-no-link
# plus ASan/UBSan (CMAKE_CXX_FLAGS); these executables add libFuzzer's main.
# The parser's sources (units, orbit terms, scenario) are compiled here into one
# static library, so the fuzz build needs neither the SUNDIALS shared library
# (whose --no-undefined link clang's static sanitizer runtime cannot satisfy)
# nor the rest of the simulator.
file(GLOB ARISIM_FUZZ_PARSER_SOURCES CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/units/*.cpp ${PROJECT_SOURCE_DIR}/src/orbit/*.cpp ${PROJECT_SOURCE_DIR}/src/scenario/*.cpp)
add_library(arisim_fuzz_parser STATIC ${ARISIM_FUZZ_PARSER_SOURCES})
target_link_libraries(arisim_fuzz_parser PUBLIC arisim_base)
foreach(t fuzz_scenario fuzz_csv)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE arisim_fuzz_parser)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
