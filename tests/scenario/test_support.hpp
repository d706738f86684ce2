// Helpers for the scenario tests: catch an InputError, a minimal valid scenario.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "arisim/error.hpp"
#include "arisim/scenario/loader.hpp"

namespace arisim::test {

// A small valid scenario: rack at lines 4-8, inertia on line 8.
inline const char* kMinimal =
    "name: t\n"                                              // 1
    "orbit:\n"                                               // 2
    "  altitude: 400 km\n"                                   // 3
    "racks:\n"                                               // 4
    "  - name: rack\n"                                       // 5
    "    mass: 800 kg\n"                                     // 6
    "    position: [0 m, 3 m, 1.5 m]\n"                      // 7
    "    inertia: [[250 kg*m^2, 0, 0], [0, 260 kg*m^2, 0], [0, 0, 110 kg*m^2]]\n"; // 8

// The InputError that loading `text` throws; a failed expectation if none.
inline InputError load_error(const std::string& text, const std::vector<std::string>& overrides = {},
                             const std::string& file = "test.yaml") {
  try {
    load_scenario_text(text, file, overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text;
  return InputError("", -1, "", "");
}

inline bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

}  // namespace arisim::test
