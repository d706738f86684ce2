// arisim modes: natural frequencies, damping ratios and mode shapes of the
// system analysis::linear_view builds (thesis or linearised full model, the
// rack's ARIS loop closed unless --open-loop).
#include <cstdio>
#include <iostream>
#include <memory>

#include "arisim/analysis/views.hpp"
#include "arisim/error.hpp"
#include "arisim/linear/modes.hpp"
#include "arisim/linear/scenario_options.hpp"
#include "arisim/scenario/loader.hpp"
#include "command.hpp"

namespace arisim::cli {
namespace {

struct ModesArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string model = "thesis";
  std::string rack;
  std::string thesis_terms = "off";
  bool open_loop = false;
  bool closed_loop = false;  // accepted, no effect
  bool json = false;
};

}  // namespace

// Shared with cmd_freqresp.cpp and cmd_rme.cpp.
int cli_rack_index(const Scenario& sc, const std::string& name) { return linear::rack_index_named(sc, name); }

namespace {

Registrar modes_cmd("modes", 40, [](CLI::App& app) -> std::function<int()> {
  auto a = std::make_shared<ModesArgs>();
  app.description(
      "Natural frequencies, damping ratios and mode shapes of a rack.\n"
      "--model thesis (default): the thesis's linear rigid-rack model (Eq. 73; --thesis-terms scenario adds the\n"
      "linearised orbital terms switched on in the scenario).  --model full (or linearized): the full Simbody\n"
      "model linearised about its equilibrium (every free body: racks, and a free station, which stays free\n"
      "here).  If the rack has an enabled ARIS, every model includes its controller (the loop is closed) and\n"
      "the modes are the closed-loop poles in which the rack's motion takes part (participation >= 0.05):\n"
      "undamped_hz = |lambda|/2pi, damped_hz = |Im lambda|/2pi, damping_ratio = -Re lambda/|lambda|, one\n"
      "order; --open-loop leaves the rack's ARIS out (the rack on its umbilicals alone).  Without a closed\n"
      "loop: undamped modes of M^-1 K and, sorted on their own, the damped frequencies and ratios.\n"
      "A flexible station (station.mode: flexible) with --model full: every pole of the coupled system\n"
      "(station modes, rack modes, controller modes; none left out), each labelled by the part that dominates\n"
      "it: its share of participation (|l_jk r_kj| summed over the part's states, over all states) in the\n"
      "station (rigid-body DOFs and modal coordinates), the racks and the ARIS controllers.\n"
      "Shapes are [dx, dy, dz, rx, ry, rz] per body (m, rad), unit largest component.");
  app.add_option("scenario", a->scenario, "scenario YAML file")->required();
  app.add_option("--set", a->sets, "override a scenario value: key.path=value")->take_all();
  app.add_option("--model", a->model, "thesis (default) | full | linearized (the same as full)")
      ->check(CLI::IsMember({"thesis", "full", "linearized"}));
  app.add_option("--rack", a->rack, "rack name (default: the first rack)");
  app.add_option("--thesis-terms", a->thesis_terms, "thesis model: off (default: Eq. 73) | scenario")
      ->check(CLI::IsMember({"off", "scenario"}));
  app.add_flag("--open-loop", a->open_loop, "leave the rack's ARIS out (its loop open); the header says so");
  app.add_flag("--closed-loop", a->closed_loop,
               "accepted for old scripts and ignored: an enabled ARIS is always closed unless --open-loop");
  app.add_flag("--json", a->json,
               "print {\"model\", \"loop\", \"rack\", \"undamped_hz\", \"damped_hz\", \"damping_ratio\", \"shapes\", "
               "\"dofs\"[, \"participation\"][, \"dominant\", \"share\": {\"station\", \"rack\", \"controller\"}]}\n"
               "(dominant and share: a flexible station)");
  return [a]() {
    if (a->open_loop && a->closed_loop)
      throw InputError("", 0, "--open-loop", "--open-loop and --closed-loop contradict each other");
    const Scenario sc = load_scenario(a->scenario, a->sets);
    analysis::ViewOptions vo;
    vo.model = a->model == "thesis" ? analysis::ViewModel::Thesis : analysis::ViewModel::Full;
    vo.loop = a->open_loop ? analysis::ViewLoop::Open : analysis::ViewLoop::Default;
    vo.rack = a->rack;
    vo.thesis_terms = a->thesis_terms == "scenario";
    vo.prescribe_free_station = false;  // every free body's modes
    const analysis::LinearView v = analysis::linear_view(sc, vo);
    for (const auto& n : v.notes) std::cerr << "note: " << n << "\n";
    analysis::ViewModes r = analysis::view_modes(v);
    const std::string model = r.model;
    if (a->json) {
      linear::write_mode_table_json(std::cout, r);
      return 0;
    }
    std::printf("modes of '%s', model %s, %s loop (%zu DOF): %s\n", r.rack.c_str(), model.c_str(), r.loop.c_str(),
                r.dofs.size(), v.description.c_str());
    std::printf("%3s %14s %14s %10s%s", "j", "undamped_hz", "damped_hz", "zeta", r.poles ? "  particip." : "");
    if (!r.dominant.empty()) {
      std::printf(" %10s", "dominant");
      for (const auto& p : r.part_names) std::printf(" %10s", p.c_str());
    }
    std::printf("   shape [");
    for (size_t k = 0; k < r.dofs.size(); ++k) std::printf("%s%s", k ? ", " : "", r.dofs[k].c_str());
    std::printf("]\n");
    for (size_t j = 0; j < r.undamped_hz.size(); ++j) {
      std::printf("%3zu %14.9f ", j, r.undamped_hz[j]);
      if (j < r.damped_hz.size()) std::printf("%14.9f %10.6f", r.damped_hz[j], r.damping_ratio[j]);
      else std::printf("%14s %10s", "", "");
      if (r.poles) std::printf(" %11.4f", r.participation[j]);
      if (!r.dominant.empty()) {
        std::printf(" %10s", r.dominant[j].c_str());
        for (const auto& sh : r.shares) std::printf(" %10.4f", sh[j]);
      }
      std::printf("   [");
      for (Eigen::Index k = 0; k < r.shapes[j].size(); ++k) std::printf("%s%+.4f", k ? ", " : "", r.shapes[j][k]);
      std::printf("]\n");
    }
    if (!r.dominant.empty())
      std::printf("(every pole of the coupled system with the flexible station, by natural frequency; undamped_hz = "
                  "|lambda|/2pi; particip.: the rack's; station/rack/controller: each part's share of participation, "
                  "dominant: the largest)\n");
    else if (r.poles)
      std::printf("(closed-loop poles with the rack's participation >= 0.05, by natural frequency; undamped_hz = "
                  "|lambda|/2pi)\n");
    else
      std::printf("(undamped and damped lists are each sorted by frequency; shapes belong to undamped_hz)\n");
    return 0;
  };
});

}  // namespace
}  // namespace arisim::cli
