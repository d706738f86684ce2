# Micro-benchmarks of the hot kernels (Google Benchmark).  Built only when the
# top-level CMakeLists finds `benchmark`; not a test (no add_test): run it by hand
#   build-bench/benchmarks/bench_kernels
# or through benchmarks/run_benchmarks.sh, which also times whole `arisim run`s.
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE arisim_core benchmark::benchmark arisim_warnings)
# Scenario files are read from the source tree.
target_compile_definitions(bench_kernels PRIVATE ARISIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
