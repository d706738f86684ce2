// python/arisim/plot.py from Python, on objects that are not files (a Result
// held in memory, an analyze result and a frequency response as dicts):
// tests/plot/result_interface.py, run with the interpreter CMake found.
// Skipped, with the reason, when CMake found none.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli/plot_python.hpp"
#include "common/cli_run.hpp"

TEST(PlotModule, FiguresOfAResultInMemoryMarkTheExceedingBandAndCase) {
  if (std::string(arisim::cli::kPlotPython).empty())
    GTEST_SKIP() << "no Python with numpy, h5py and matplotlib was found when the build was configured (tried: "
                 << arisim::cli::kPlotPythonTried << ")";
  const std::string src = ARISIM_SOURCE_DIR;
  const auto out = std::filesystem::temp_directory_path() / "arisim_plot_test_module";
  std::filesystem::remove_all(out);
  const auto r = arisim::test::run_process(
      {arisim::cli::kPlotPython, src + "/tests/plot/result_interface.py", src, out.string()});
  EXPECT_EQ(r.status, 0) << r.output();
  EXPECT_NE(r.out.find("all checks passed"), std::string::npos) << r.output();
  for (const char* f : {"memory_time.png", "memory_bands.png", "memory_sweep.png", "memory_bode.png"})
    EXPECT_TRUE(std::filesystem::exists(out / f)) << f;
}
