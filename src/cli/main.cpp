// arisim command line: parse, dispatch to the chosen subcommand, map errors to
// exit statuses (0 ok, 1 internal error, 2 bad input or failed run).
#include <algorithm>
#include <iostream>

#include "arisim/error.hpp"
#include "arisim/units/units.hpp"
#include "arisim/version.hpp"
#include "command.hpp"

namespace arisim::cli {
std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}
}  // namespace arisim::cli

int main(int argc, char** argv) {
  using namespace arisim;
  CLI::App app{
      "arisim: orbital multibody simulator for ARIS-isolated microgravity racks.\n"
      "Units are SI inside.  Every dimensional value in a scenario or sweep file and in --set carries its unit\n"
      "(\"54.916 slug\", \"100 Hz\"; `arisim units` lists them); numeric options take units too (--duration\n"
      "\"10 s\", --fmax \"20 Hz\"), where a bare number is SI.  Note: `run -o/--output` names the HDF5 file,\n"
      "while `freqresp --output` names the response's output signal (its file option is -o/--output-file).\n"
      "Accelerations are reported as specific force (what an accelerometer reads)."};
  app.set_version_flag("--version", std::string("arisim ") + kVersion + " (git " + kGitCommit + ")");
  app.require_subcommand(1);
  auto& cmds = cli::registry();
  std::sort(cmds.begin(), cmds.end(), [](auto& a, auto& b) { return a.order < b.order; });
  std::vector<std::function<int()>> actions;
  std::vector<CLI::App*> subs;
  for (auto& c : cmds) {
    CLI::App* sub = app.add_subcommand(c.name);
    subs.push_back(sub);
    actions.push_back(c.setup(*sub));
  }
  // an unknown first word: say which, and the commands there are
  if (argc > 1 && argv[1][0] != '-') {
    const std::string word = argv[1];
    if (std::none_of(cmds.begin(), cmds.end(), [&](const cli::Command& c) { return c.name == word; })) {
      std::string names, near;
      int best = 3;
      for (const auto& c : cmds) {
        names += (names.empty() ? "" : ", ") + c.name;
        const int d = units::edit_distance(word, c.name);
        if (d < best) best = d, near = c.name;
      }
      std::cerr << "arisim: error: unknown command '" << word << "'"
                << (near.empty() ? "" : " (did you mean '" + near + "'?)") << "; commands: " << names
                << " (arisim --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }
  try {
    for (size_t i = 0; i < subs.size(); ++i)
      if (subs[i]->parsed()) return actions[i]();
  } catch (const InputError& e) {
    std::cerr << "arisim: error: " << e.what() << "\n";
    return 2;
  } catch (const RunError& e) {
    std::cerr << "arisim: run failed: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "arisim: internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
