// The frequency-domain views of a flexible station (station.mode: flexible)
// against physics: the node-force channels of the linearised full model
// (freqresp inputs station.node.NAME.force.*, outputs station.node.NAME.accel.*)
// against the analytic transfer functions of one mode and a rack on a spring;
// the sine dwell on the nonlinear model against the linearisation; the
// coupled system's modes (modes --model full) against the analytic coupled
// frequencies, with their labels; the refusals of the node names where they do
// not exist.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "arisim/analysis/sine_dwell.hpp"
#include "arisim/analysis/views.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "common/cli_run.hpp"
#include "common/flexible_cases.hpp"

using namespace arisim;

namespace {

constexpr double kTwoPi = 6.283185307179586;

// Station rigid mass Ms (free), one mode (w0, zeta, shape phi along x) at the
// node at the station CM, rack m on a spring k to the node, force F along x at
// the node.  With the node displacement N = xs + phi eta,
//   Ms xs'' = F - f_u,  eta'' + 2 zeta w0 eta' + w0^2 eta = phi (F - f_u),
//   m xr'' = k (N - xr),  f_u = k (N - xr) (the spring's pull on the station):
// in Laplace, xr = k N / (m s^2 + k), f_u = Z N with Z = k m s^2 / (m s^2 + k),
// N = G (F - Z N) with G = 1/(Ms s^2) + phi^2 / (s^2 + 2 zeta w0 s + w0^2) (the
// free station's receptance at the node), so
//   node acceleration / F = s^2 G / (1 + Z G),  rack acceleration / F = that x k / (m s^2 + k).
struct TwoDof {
  double Ms, m, k, f0, zeta, phi;
  std::complex<double> node(double f) const {
    const std::complex<double> s(0.0, kTwoPi * f);
    const double w0 = kTwoPi * f0;
    const std::complex<double> G = 1.0 / (Ms * s * s) + phi * phi / (s * s + 2.0 * zeta * w0 * s + w0 * w0);
    const std::complex<double> Z = k * m * s * s / (m * s * s + k);
    return s * s * G / (1.0 + Z * G);
  }
  std::complex<double> rack(double f) const {
    const std::complex<double> s(0.0, kTwoPi * f);
    return node(f) * k / (m * s * s + k);
  }
  // The undamped coupled frequencies [Hz]: with mu = 1 + m/Ms,
  // m l^2 - (k mu + m (w0^2 + k phi^2)) l + k mu w0^2 = 0, l = w^2.
  std::pair<double, double> coupled_hz() const {
    const double w = kTwoPi * f0, mu = 1.0 + m / Ms;
    const double B = k * mu + m * (w * w + k * phi * phi);
    const double disc = std::sqrt(B * B - 4.0 * m * k * mu * w * w);
    return {std::sqrt((B - disc) / (2.0 * m)) / kTwoPi, std::sqrt((B + disc) / (2.0 * m)) / kTwoPi};
  }
};

// The rack's own mode (about 1 Hz on the rigid station) below the station's
// mode (3 Hz, modal mass 5 t): two well separated coupled modes, each
// dominated by one part.  The umbilical's y and z stiffness differ from x, so
// that no other rack mode shares the coupled frequencies.
TwoDof two_dof(double zeta) { return {2.0e4, 800.0, 3.0e4, 3.0, zeta, 1.0 / std::sqrt(5.0e3)}; }

Scenario scenario_of(const TwoDof& c) {
  Scenario s = test::one_node_station(c.Ms, c.m, c.k, {{c.f0, c.phi}}, 0, c.zeta);
  s.umbilicals[0].stiffness(1, 1) = 1.7 * c.k;
  s.umbilicals[0].stiffness(2, 2) = 2.3 * c.k;
  return s;
}

analysis::LinearView full_view(const Scenario& s) {
  analysis::ViewOptions vo;
  vo.model = analysis::ViewModel::Full;
  return analysis::linear_view(s, vo);
}

}  // namespace

// freqresp --model full --method linear: the node force to the node's and
// the rack's specific force, against the analytic 2-DOF transfer functions,
// below, at and between and above the two resonances.
TEST(FlexibleViews, NodeForceResponseMatchesTheAnalyticTwoDofSystem) {
  const TwoDof c = two_dof(0.01);
  const Scenario s = scenario_of(c);
  const analysis::LinearView v = full_view(s);
  const int in = analysis::view_input_index(s, analysis::ViewModel::Full, "station.node.site.force.x");
  const int o_node = analysis::view_output_index(s, analysis::ViewModel::Full, "station.node.site.accel.x");
  const int o_rack = analysis::view_output_index(s, analysis::ViewModel::Full, "rack.accel.x");
  EXPECT_EQ(v.ss.input_names.at(in), "station.node.site.force.x");
  EXPECT_EQ(v.ss.output_names.at(o_node), "station.node.site.accel.x");
  const auto [f1, f2] = c.coupled_hz();
  std::printf("coupled frequencies %.6f Hz and %.6f Hz\n", f1, f2);
  const linear::FreqRespSolver solver(v.ss);
  double worst = 0.0;
  for (const double f : {0.05, 0.5, f1 * 0.999, f1, f1 * 1.001, 1.8, f2 * 0.999, f2, f2 * 1.001, 6.0, 20.0}) {
    const Eigen::VectorXcd h = solver.evaluate_input(f, in);
    const std::complex<double> an = c.node(f), ar = c.rack(f);
    const double en = std::abs(h(o_node) - an) / std::abs(an), er = std::abs(h(o_rack) - ar) / std::abs(ar);
    std::printf("  %9.6f Hz: node |H| %.6e (rel. error %.2e), rack |H| %.6e (rel. error %.2e) [1/kg]\n", f,
                std::abs(an), en, std::abs(ar), er);
    EXPECT_LT(en, 1e-6) << f << " Hz";
    EXPECT_LT(er, 1e-6) << f << " Hz";
    worst = std::max({worst, en, er});
  }
  std::printf("largest relative error %.2e (bound 1e-6)\n", worst);
  // the other node axes see the free station and the rack on its y/z springs, not the mode
  const int in_y = analysis::view_input_index(s, analysis::ViewModel::Full, "station.node.site.force.y");
  const int o_y = analysis::view_output_index(s, analysis::ViewModel::Full, "station.node.site.accel.y");
  const std::complex<double> hy = solver.evaluate_input(6.0, in_y)(o_y);
  TwoDof rigid_y = c;
  rigid_y.phi = 0.0;
  rigid_y.k = 1.7 * c.k;
  EXPECT_LT(std::abs(hy - rigid_y.node(6.0)) / std::abs(rigid_y.node(6.0)), 1e-6);
}

// freqresp --method sine: the sine force on the node (a point force on the
// node, as scenarios apply it) through the nonlinear model, started on the
// linear steady state, against the linearisation.
TEST(FlexibleViews, SineDwellOnTheNodeAgreesWithTheLinearisation) {
  const TwoDof c = two_dof(0.01);
  const Scenario s = scenario_of(c);
  const analysis::LinearView v = full_view(s);
  const int in = analysis::view_input_index(s, analysis::ViewModel::Full, "station.node.site.force.x");
  const auto [f1, f2] = c.coupled_hz();
  const std::vector<double> freqs = {0.4, f1, 2.0, f2};
  linear::SineOptions so;
  so.min_fit_time = 4.0;
  const linear::FreqRespSolver solver(v.ss);
  for (const char* out : {"station.node.site.accel.x", "rack.accel.x"}) {
    const int o = analysis::view_output_index(s, analysis::ViewModel::Full, out);
    const linear::SineDwellResult r = analysis::sine_dwell(s, in, o, freqs, linear::FullLinearOptions{}, so);
    EXPECT_EQ(r.resp.input, "station.node.site.force.x");
    EXPECT_EQ(r.resp.output, out);
    EXPECT_EQ(r.resp.units, "(m/s^2)/N");
    for (size_t i = 0; i < freqs.size(); ++i) {
      const std::complex<double> hl = solver.evaluate_input(freqs[i], in)(o);
      const double e = std::abs(r.points[i].h - hl) / std::abs(hl);
      std::printf("  %s at %.6f Hz: amplitude %.4g N, sine |H| %.8e, linear %.8e, relative difference %.2e, "
                  "fit residual %.1e\n",
                  out, freqs[i], r.points[i].amplitude, std::abs(r.points[i].h), std::abs(hl), e,
                  r.points[i].residual_rel);
      EXPECT_LT(e, 1e-7) << out << " at " << freqs[i] << " Hz";
    }
  }
}

// modes --model full on a flexible station: the two coupled frequencies are
// poles of the coupled system, the one near the station's mode labelled
// "station", the one near the rack's own "rack".
TEST(FlexibleViews, CoupledModesHaveTheAnalyticFrequenciesAndTheirLabels) {
  const TwoDof c = two_dof(0.0);
  analysis::ViewOptions vo;
  vo.model = analysis::ViewModel::Full;
  vo.prescribe_free_station = false;  // as `arisim modes`
  const analysis::ViewModes m = analysis::view_modes(analysis::linear_view(scenario_of(c), vo));
  ASSERT_TRUE(m.poles);
  ASSERT_EQ(m.part_names, (std::vector<std::string>{"station", "rack", "controller"}));
  ASSERT_EQ(m.dominant.size(), m.undamped_hz.size());
  const auto [f1, f2] = c.coupled_hz();
  for (const auto& [f, label] : {std::pair<double, std::string>{f1, "rack"}, {f2, "station"}}) {
    size_t best = 0;
    for (size_t j = 0; j < m.undamped_hz.size(); ++j)
      if (std::abs(m.undamped_hz[j] - f) < std::abs(m.undamped_hz[best] - f)) best = j;
    const double e = std::abs(m.undamped_hz[best] - f) / f;
    std::printf("coupled mode %.9f Hz: pole at %.9f Hz (%.2e relative), dominant %s (station %.4f, rack %.4f, "
                "controller %.4f)\n",
                f, m.undamped_hz[best], e, m.dominant[best].c_str(), m.shares[0][best], m.shares[1][best],
                m.shares[2][best]);
    EXPECT_LT(e, 1e-6);
    EXPECT_EQ(m.dominant[best], label);
    EXPECT_GT(m.shares[label == "station" ? 0 : 1][best], 0.5);
  }
}

namespace {

// A flexible station with one node "site" (and its rigid twin), as YAML.
std::string write_yaml(const std::filesystem::path& dir, const std::string& name, bool flexible) {
  std::string y = "name: " + name +
                  "\n"
                  "duration: 10 s\n"
                  "orbit: {altitude: 400 km, eccentricity: 0}\n"
                  "station:\n"
                  "  mode: " +
                  std::string(flexible ? "flexible" : "free") +
                  "\n"
                  "  mass: 2.0e4 kg\n"
                  "  inertia: {diagonal: [1e7, 1e7, 1e7], unit: kg*m^2}\n";
  if (flexible)
    y += "  nodes:\n"
         "    - {name: site, position: [0 m, 0 m, 0 m]}\n"
         "  modes:\n"
         "    - frequency: 3 Hz\n"
         "      damping_ratio: 0.01\n"
         "      modal_mass: 5.0e3 kg\n"
         "      shape:\n"
         "        site: {translation: [1.0, 0.0, 0.0], rotation: [0 rad/m, 0 rad/m, 0 rad/m]}\n";
  y += "racks:\n"
       "  - name: rack\n"
       "    mass: 800 kg\n"
       "    inertia: {diagonal: [200, 200, 100], unit: kg*m^2}\n"
       "umbilicals:\n"
       "  - name: umbilical\n"
       "    rack: rack\n"
       "    k_translation: [3e4 N/m, 5.1e4 N/m, 6.9e4 N/m]\n"
       "    k_rotation: [100 N*m/rad, 100 N*m/rad, 100 N*m/rad]\n";
  const std::filesystem::path p = dir / (name + ".yaml");
  std::ofstream(p) << y;
  return p.string();
}

struct Yamls {
  std::filesystem::path dir;
  std::string flexible, rigid;
  Yamls() {
    dir = std::filesystem::temp_directory_path() / ("arisim_flexviews_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    flexible = write_yaml(dir, "flex", true);
    rigid = write_yaml(dir, "rigid", false);
  }
  ~Yamls() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

}  // namespace

// The node names where they do not exist: each refused with the name, the
// reason and what to do; accepted where they do; --help names them.
TEST(FlexibleViews, CliRefusesNodeChannelsWhereThereAreNone) {
  const Yamls y;
  struct Case {
    std::string args, must1, must2;
  };
  const std::vector<Case> cases = {
      {"freqresp " + y.flexible + " --input station.node.site.force.x --output rack.accel.x",
       "'station.node.site.force.x' is a station node's channel", "--model full"},
      {"freqresp " + y.flexible + " --model thesis --input rack.force.x --output station.node.site.accel.x",
       "thesis model's station is rigid", "station.mode: flexible"},
      {"freqresp " + y.rigid + " --model full --input station.node.site.force.x --output rack.accel.x",
       "the scenario's station is rigid (station.mode: free)", "station.mode: flexible"},
      {"freqresp " + y.rigid + " --method sine --input rack.force.x --output station.node.site.accel.z",
       "'station.node.site.accel.z': the scenario's station is rigid", "station.nodes"},
      {"freqresp " + y.flexible + " --model full --input station.node.pump.force.x --output rack.accel.x",
       "no station node named 'pump'", "known nodes: site"},
      {"freqresp " + y.flexible + " --model full --input rack.force.x --output station.node.nope.accel.y",
       "no station node named 'nope'", "known nodes: site"},
      {"freqresp " + y.flexible + " --model full --input station.node.site.force.w --output rack.accel.x",
       "station.node.NAME.force.x|y|z", "input 'station.node.site.force.w'"},
      {"freqresp " + y.flexible + " --model full --input station.node.site.accel.x --output rack.accel.x",
       "a node input is station.node.NAME.force.x|y|z", "(station.node.NAME.accel is an output)"},
  };
  for (const Case& c : cases) {
    const test::CommandResult r = test::run_arisim(c.args);
    EXPECT_EQ(r.status, 2) << c.args << "\n" << r.output();
    EXPECT_NE(r.err.find(c.must1), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.must2), std::string::npos) << c.args << "\n" << r.err;
    std::printf("refused: %s", r.err.c_str());
  }
  const test::CommandResult ok = test::run_arisim("freqresp " + y.flexible +
                                                  " --model full --input station.node.site.force.x --output "
                                                  "station.node.site.accel.x --fmin '1 Hz' --fmax '2 Hz' --points 2 --json");
  EXPECT_EQ(ok.status, 0) << ok.output();
  EXPECT_NE(ok.out.find("\"units\": \"(m/s^2)/N\""), std::string::npos) << ok.out;
  const test::CommandResult modes = test::run_arisim("modes " + y.flexible + " --model full --json");
  EXPECT_EQ(modes.status, 0) << modes.output();
  EXPECT_NE(modes.out.find("\"dominant\""), std::string::npos) << modes.out;
  EXPECT_NE(modes.out.find("\"station\""), std::string::npos) << modes.out;
  // --help says so
  const test::CommandResult hf = test::run_arisim("freqresp --help"), hm = test::run_arisim("modes --help");
  EXPECT_NE(hf.out.find("station.node.NAME.force.x|y|z"), std::string::npos) << hf.out;
  EXPECT_NE(hf.out.find("station.node.NAME.accel.x|y|z"), std::string::npos) << hf.out;
  EXPECT_NE(hm.out.find("\"dominant\""), std::string::npos) << hm.out;
  const test::CommandResult rigid = test::run_arisim("modes " + y.rigid + " --model full --json");
  EXPECT_EQ(rigid.status, 0) << rigid.output();
  EXPECT_EQ(rigid.out.find("\"dominant\""), std::string::npos) << rigid.out;
}
