// Subcommand registry: each src/cli/cmd_*.cpp file registers its subcommand
// with a static Registrar, so main.cpp never changes when one is added.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace arisim::cli {

// A subcommand sets itself up on `app` and returns the action to run when it
// was chosen.  The action returns the process exit status.
using Setup = std::function<std::function<int()>(CLI::App& app)>;

struct Command {
  std::string name;
  Setup setup;
  int order;  // position in --help
};

std::vector<Command>& registry();

struct Registrar {
  Registrar(std::string name, int order, Setup setup) {
    registry().push_back({std::move(name), std::move(setup), order});
  }
};

}  // namespace arisim::cli
