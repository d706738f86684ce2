// arisim units | keys [PREFIX] | template [NAME]: what a scenario file may say,
// printed from the binary (the same tables docs/scenario-reference.md holds).
#include <cstdio>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "arisim/error.hpp"
#include "arisim/scenario/schema.hpp"
#include "arisim/scenario/templates.hpp"
#include "arisim/units/units.hpp"
#include "command.hpp"

namespace arisim::cli {
namespace {

Registrar units_cmd("units", 60, [](CLI::App& app) -> std::function<int()> {
  app.description(
      "List every unit name a scenario, sweep file, --set value or command-line option accepts: its dimension\n"
      "and its SI value.  Units combine with '*', '/', spaces and integer powers: \"lbf*ft/rad\",\n"
      "\"(m/s^2)^2/Hz\", \"kg m^2\".");
  return []() {
    std::printf("%-10s %-28s %-22s %s\n", "unit", "dimension", "SI value", "note");
    for (const auto& e : units::unit_list()) {
      char si[64];
      std::snprintf(si, sizeof si, "%.12g %s", e.value.factor, units::si_unit_name(e.value.dim).c_str());
      std::printf("%-10s %-28s %-22s %s\n", e.name.c_str(), units::dimension_name(e.value.dim).c_str(), si,
                  e.note.c_str());
    }
    std::printf("\nrefused as ambiguous: mg (milligram or milli-g: write 1e-6 kg or milli_g), lb (lbf or lbm), "
                "G (write g0), Nm (write N*m)\n");
    return 0;
  };
});

Registrar keys_cmd("keys", 61, [](CLI::App& app) -> std::function<int()> {
  auto prefix = std::make_shared<std::string>();
  auto markdown = std::make_shared<bool>(false);
  app.description(
      "Print the scenario keys (all, or those starting with PREFIX, e.g. racks[].aris or disturbers): type,\n"
      "dimension and accepted units or allowed values, default, and what the key means.  The same reference,\n"
      "with the CSV input and sweep file formats: docs/scenario-reference.md.");
  app.add_option("prefix", *prefix, "key prefix, e.g. orbit, racks[], disturbances.station");
  app.add_flag("--markdown", *markdown, "print the whole reference as Markdown (docs/scenario-reference.md)");
  return [prefix, markdown]() {
    if (*markdown) {
      std::cout << schema::schema_reference_markdown();
      return 0;
    }
    try {
      std::cout << schema::schema_reference_text(*prefix);
    } catch (const std::invalid_argument& e) {
      throw InputError("", 0, "prefix", e.what());
    }
    return 0;
  };
});

Registrar template_cmd("template", 62, [](CLI::App& app) -> std::function<int()> {
  auto name = std::make_shared<std::string>("passive");
  app.description(
      "Print a commented scenario to start from: passive (the thesis's baseline rack on its umbilicals,\n"
      "a small station vibration), aris (the same isolated by ARIS) or disturber (a fan on the rack).\n"
      "  arisim template aris > my.yaml && arisim validate my.yaml");
  app.add_option("name", *name, "passive (default) | aris | disturber")
      ->check(CLI::IsMember(scenario_template_names()));
  return [name]() {
    std::cout << scenario_template(*name);
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
