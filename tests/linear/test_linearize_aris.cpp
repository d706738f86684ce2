// Linearisation of the full Simbody model with the ARIS controller on
// (linear/linearize_full.hpp: state [z; z'; y; y'; xc]): against the linear
// closed loop assembled from the thesis rigid-rack plant and the same
// controller block (aris::rack_plant + aris::close_loop), with every orbital
// term off; and stable with every term on.
#include "arisim/aris/controller.hpp"
#include "arisim/elements/stiffness.hpp"
#include "arisim/linear/freqresp.hpp"
#include "arisim/linear/linearize_full.hpp"
#include "arisim/model/aris_force.hpp"
#include "arisim/orbit/terms.hpp"
#include "arisim/scenario/loader.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <cstdio>

using namespace arisim;
using namespace arisim::linear;

namespace {
Scenario shipped_aris() { return load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/baseline_aris.yaml"); }

Scenario terms_off(Scenario s) {
  for (const auto& t : kTermTable) s.terms.*(t.flag) = false;
  return s;
}

// The states without the station's [y; y'] integrators: A is block triangular
// in them (y'' is an input), so these are the eigenvalues that decide stability.
Eigen::VectorXcd loop_eigenvalues(const FullLinearModel& m) {
  std::vector<int> keep;
  for (int i = 0; i < m.ss.A.rows(); ++i)
    if (!(m.station_states && i >= 2 * m.n_mech && i < 2 * m.n_mech + 12)) keep.push_back(i);
  aris::Lti l;
  l.A.resize(keep.size(), keep.size());
  for (size_t r = 0; r < keep.size(); ++r)
    for (size_t c = 0; c < keep.size(); ++c) l.A(r, c) = m.ss.A(keep[r], keep[c]);
  l.B.resize(keep.size(), 0);
  l.C.resize(0, keep.size());
  l.D.resize(0, 0);
  return l.poles();  // balanced: the controller's entries span many decades
}
}  // namespace

TEST(LinearizeAris, StateLayout) {
  const FullLinearModel m = linearize_full(terms_off(shipped_aris()));
  EXPECT_EQ(m.n_mech, 6);
  EXPECT_TRUE(m.station_states);
  EXPECT_EQ(m.controller_states, 74);
  EXPECT_EQ(m.controller_start, 24);
  EXPECT_EQ(m.ss.A.rows(), 98);
  EXPECT_EQ(m.ss.state_names.size(), 98u);
  EXPECT_EQ(m.ss.state_names[24], "aris.xc.0");
  EXPECT_LT(m.equilibrium_residual, 1e-12);
}

// Terms off: the rigid-rack plant of Eq. 73 with the full model's damping (the
// umbilicals' modal damping, C = modal_damping(M, K_umb, zeta); the actuators'
// flex joints add stiffness only) closed by the same controller block.  The
// station x, y, z -> rack CM specific force and the rack force -> specific force
// diagonal pairs agree within 1e-3 dB and 0.01 deg over 0.01-1 Hz (measured
// 2.5e-6 dB, 1e-5 deg); the
// closed-loop poles agree to 1e-6 relative (measured 3.5e-8).
TEST(LinearizeAris, TermsOffEqualsLinearClosedLoop) {
  const Scenario sc = terms_off(shipped_aris());
  const FullLinearModel full = linearize_full(sc);
  const ArisSetup setup = build_aris_setup(sc, sc.aris.front());
  const double zeta = *sc.umbilicals[0].damping_ratio;
  const Mat6 C = modal_damping(setup.M, setup.K_umb, zeta);
  const aris::Lti plant = aris::rack_plant(setup.M, setup.K, C, full.force_point);
  std::vector<int> y_idx(12), u_idx(6), k_idx(6);
  for (int i = 0; i < 12; ++i) y_idx[i] = i;
  for (int i = 0; i < 6; ++i) u_idx[i] = 9 + i, k_idx[i] = 8 + i;
  const aris::Lti loop = aris::close_loop(plant, setup.controller.ss, y_idx, u_idx, k_idx);

  const FreqRespSolver fs(full.ss);
  const std::vector<double> f = logspace_hz(0.01, 1.0, 41);
  double worst_db = 0.0, worst_deg = 0.0;
  for (int k = 0; k < 3; ++k)
    for (int kind = 0; kind < 2; ++kind) {
      const int in_full = kind == 0 ? k : 6 + k;  // station.accel.k | rack.force.k
      const int in_loop = kind == 0 ? k : 6 + k;  // y''_k | F_k at r_p
      for (double fk : f) {
        const std::complex<double> hf = fs.evaluate_input(fk, in_full)(k);
        const std::complex<double> hl = loop.freq_hz(fk)(k, in_loop);
        const double db = 20.0 * std::log10(std::abs(hf) / std::abs(hl));
        const double deg = std::arg(hf / hl) * 180.0 / M_PI;
        if (std::abs(db) > worst_db) worst_db = std::abs(db);
        worst_deg = std::max(worst_deg, std::abs(deg));
        EXPECT_LT(std::abs(db), 1e-3) << (kind ? "rack.force." : "station.accel.") << k << " at " << fk << " Hz";
        EXPECT_LT(std::abs(deg), 1e-2) << (kind ? "rack.force." : "station.accel.") << k << " at " << fk << " Hz";
      }
    }
  std::printf("terms off, 6 diagonal pairs over 0.01-1 Hz: worst |full - linear loop| = %.2e dB, %.2e deg\n",
              worst_db, worst_deg);

  // poles: every pole of the linear loop has a partner in the linearisation
  const Eigen::VectorXcd pl = loop.poles(), pf = loop_eigenvalues(full);
  ASSERT_EQ(pl.size(), pf.size());
  double worst_rel = 0.0;
  for (Eigen::Index i = 0; i < pl.size(); ++i) {
    double best = 1e300;
    for (Eigen::Index j = 0; j < pf.size(); ++j) best = std::min(best, std::abs(pl(i) - pf(j)));
    worst_rel = std::max(worst_rel, best / std::max(1.0, std::abs(pl(i))));
  }
  std::printf("closed-loop poles: worst |p_full - p_linear| / max(1, |p|) = %.2e; max Re = %.3e 1/s\n", worst_rel,
              pf.real().maxCoeff());
  // repeated poles of the 8 identical filter channels split at ~sqrt(roundoff)
  EXPECT_LT(worst_rel, 1e-6);
  EXPECT_LT(pf.real().maxCoeff(), 0.0);
}

// Every orbital term on: still a stable closed loop, and the controller rows
// see the orbital terms only through the plant (the xc' rows of the controller
// columns are the controller's A plus its acceleration input).
TEST(LinearizeAris, TermsOnStable) {
  const FullLinearModel m = linearize_full(shipped_aris());
  const Eigen::VectorXcd p = loop_eigenvalues(m);
  std::printf("terms on: %ld closed-loop poles, max Re = %.3e 1/s\n", static_cast<long>(p.size()), p.real().maxCoeff());
  EXPECT_LT(p.real().maxCoeff(), 0.0);
  EXPECT_LT(m.equilibrium_residual, 1e-12);
}

// Extra rack.force points (FullLinearOptions::extra_force_points): their B and
// D columns, the controller's rows included, equal those of a linearisation
// with force_point there (to roundoff: max relative difference below 1e-14),
// and the model's own matrices are those without extra points (bit for bit).
TEST(LinearizeAris, ExtraForcePointsEqualLinearisingAgain) {
  const Scenario sc = shipped_aris();
  const Vec3 p0(0.1, -0.2, 0.3), p1(0.5, 0.4, -0.6), p2(-0.3, 0.0, 0.9);
  FullLinearOptions o;
  o.force_point = p0;
  const FullLinearModel plain = linearize_full(sc, o);
  o.extra_force_points = {p1, p2};
  const FullLinearModel m = linearize_full(sc, o);
  EXPECT_TRUE(m.ss.A == plain.ss.A && m.ss.B == plain.ss.B && m.ss.C == plain.ss.C && m.ss.D == plain.ss.D);
  ASSERT_EQ(m.extra_force_B.size(), 2u);
  ASSERT_EQ(m.extra_force_D.size(), 2u);
  const int i_f = parse_input_name("rack.force.x");
  int j = 0;
  for (const Vec3& p : {p1, p2}) {
    FullLinearOptions oj;
    oj.force_point = p;
    const FullLinearModel r = linearize_full(sc, oj);
    const Eigen::MatrixXd Br = r.ss.B.middleCols(i_f, 3), Dr = r.ss.D.middleCols(i_f, 3);
    const double eb = (m.extra_force_B[j] - Br).cwiseAbs().maxCoeff() / Br.cwiseAbs().maxCoeff();
    const double ed = (m.extra_force_D[j] - Dr).cwiseAbs().maxCoeff() / Dr.cwiseAbs().maxCoeff();
    // the point matters: its columns differ from force_point's by O(1)
    const double moved = (Br - plain.ss.B.middleCols(i_f, 3)).cwiseAbs().maxCoeff() / Br.cwiseAbs().maxCoeff();
    std::printf("extra force point %d: B %.2e, D %.2e from linearising again (relative); %.2e from force_point's\n", j,
                eb, ed, moved);
    EXPECT_LT(eb, 1e-14);
    EXPECT_LT(ed, 1e-14);
    EXPECT_GT(moved, 1e-3);
    ++j;
  }
}
