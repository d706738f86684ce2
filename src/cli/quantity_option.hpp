// Command-line options that hold a physical quantity: "10 s", "2 min", "20 Hz",
// "1 mHz".  A bare number is SI (the option's help says which unit that is).
// The value is parsed with units::to_si at parse time; a bad value is a usage
// error (exit status 2) naming the option and the reason.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "arisim/units/units.hpp"

namespace arisim::cli {

// Adds `name` to `app`: its value, converted to SI, is stored in `target`.  The
// help text gets "; a quantity with a unit (e.g. '10 s'), a bare number is in s".
CLI::Option* add_quantity_option(CLI::App& app, const std::string& name, double& target,
                                 const units::Dimension& dim, const std::string& help);

// The SI value of an option's text (InputError naming `option` when it is bad).
double quantity_option_value(const std::string& option, const std::string& text, const units::Dimension& dim);

// The sentence --help adds to a quantity option: "a quantity with a unit (e.g. '10 s' or '2 min'); a bare number is in s".
std::string quantity_help(const units::Dimension& dim);

}  // namespace arisim::cli
