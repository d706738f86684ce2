// arisim repair FILE: a working file left by a killed run made consistent.
#include <cstdio>
#include <filesystem>

#include "arisim/error.hpp"
#include "arisim/io/output_lock.hpp"
#include "arisim/io/recorder.hpp"
#include "command.hpp"

namespace arisim::cli {
namespace {

Registrar repair_cmd("repair", 12, [](CLI::App& app) -> std::function<int()> {
  auto file = std::make_shared<std::string>();
  app.description(
      "Make the working file of an interrupted run (OUTPUT.partial, after a kill or power loss) consistent: every\n"
      "series is cut to the rows all of them hold valid (written inside the file, finite), other datasets and\n"
      "attributes are kept, and the file stays flagged incomplete.  The repaired copy is written beside it and\n"
      "renamed over it.  FILE is the output (its OUTPUT.partial is repaired when present) or the working file.\n"
      "A checkpoint is still used by `arisim run --resume` if the rows it counts survived.");
  app.add_option("file", *file, "output FILE (repairs FILE.partial when present) or an incomplete HDF5 run file")
      ->required();
  return [file]() {
    std::string target = *file, work = *file;
    const std::string suffix = ".partial";
    if (target.size() > suffix.size() && target.compare(target.size() - suffix.size(), suffix.size(), suffix) == 0)
      target.resize(target.size() - suffix.size());
    else if (std::filesystem::exists(working_path(target)))
      work = working_path(target);
    const OutputLock lock(target);
    if (work == target && h5_read_number_attribute(work, "/", "complete").value_or(0) == 1.0)
      throw InputError(work, 0, "", "complete run: nothing to repair");
    const RepairResult r = repair_output(work);
    for (const auto& s : r.series)
      if (s.rows != r.rows)
        std::printf("%s: %ld rows, %ld valid, cut to %ld\n", s.path.c_str(), s.rows, s.valid, r.rows);
    std::printf("repaired %s: %zu series, %ld rows each; complete = 0\n", r.file.c_str(), r.series.size(), r.rows);
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
