// arisim command line: parse, dispatch to the chosen subcommand, map errors to
// exit statuses (0 ok, 1 internal error, 2 bad input or failed run).
#include <algorithm>
#include <iostream>

#include "arisim/error.hpp"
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
      "Units are SI inside; scenario files may state units (\"54.916 slug\").\n"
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
