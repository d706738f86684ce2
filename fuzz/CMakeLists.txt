# libFuzzer targets (clang only; configured with -DARISIM_FUZZ=ON, see
# scripts/fuzz.sh, which .ci/run runs whenever clang++ and libFuzzer are
# installed).  The whole project is then built with -fsanitize=fuzzer-no-link
# plus ASan/UBSan (CMAKE_CXX_FLAGS); these executables add libFuzzer's main
# and link the project's real module libraries, so that a change in what the
# loader or the model needs can never leave the fuzz build behind unnoticed.
#
# The SUNDIALS backend is a shared library linked with --no-undefined, which
# clang's static sanitizer runtimes (linked into executables only) cannot
# satisfy: it is built without instrumentation here (it is not what the
# targets test; the loader and the model are).
if(TARGET arisim_sundials)
  target_compile_options(arisim_sundials PRIVATE -fno-sanitize=all -fsanitize-coverage=0)
  target_link_options(arisim_sundials PRIVATE -fno-sanitize=all)
endif()
# fuzz_scenario: the loader, then what `arisim validate` checks beyond it
# (building the model: arisim_model); fuzz_csv: the CSV reader through the loader.
set(ARISIM_FUZZ_LIBS_fuzz_scenario arisim_model)
set(ARISIM_FUZZ_LIBS_fuzz_csv arisim_scenario)
foreach(t fuzz_scenario fuzz_csv)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE ${ARISIM_FUZZ_LIBS_${t}})
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endforeach()
