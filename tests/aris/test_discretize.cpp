// Exact ZOH / FOH discretisation (aris/discretize.hpp) against closed-form
// solutions: the scalar system, the double integrator, a first-order lag
// block, the thesis's rigid-rack plant (Eq. 73) by its eigen-decomposition,
// and the semigroup property on the stiff, badly scaled ARIS controller and
// closed loop.
#include "arisim/aris/controller.hpp"
#include "arisim/aris/discretize.hpp"
#include "arisim/elements/stiffness.hpp"
#include "common/fixtures.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>
#include <complex>
#include <cstdio>
#include <vector>

using namespace arisim;

namespace {
constexpr double kTwoPi = 6.283185307179586;

// H(z) = C (z I - Ad)^-1 Bd + D of a discrete block, column `in`, row `out`
std::complex<double> discrete_response(const aris::Lti& d, double f_hz, double T, int in, int out) {
  const std::complex<double> z = std::exp(std::complex<double>(0.0, kTwoPi * f_hz * T));
  Eigen::MatrixXcd zi = -d.A.cast<std::complex<double>>();
  zi.diagonal().array() += z;
  const Eigen::VectorXcd x = zi.partialPivLu().solve(d.B.col(in).cast<std::complex<double>>());
  return (d.C.row(out).cast<std::complex<double>>() * x)(0, 0) + d.D(out, in);
}
}  // namespace

// x'' = u: Ad = [1, T; 0, 1], Bd = [T^2 / 2; T] (Ad has a Jordan block: no
// eigen-decomposition, the exponential series ends after two terms).
TEST(Discretize, DoubleIntegratorIsAnalytic) {
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 0.0, 1.0, 0.0, 0.0;
  B << 0.0, 1.0;
  for (double T : {1e-3, 0.04, 0.5, 3.0}) {
    const aris::HoldStep d = aris::zoh(A, B, T);
    Eigen::MatrixXd Ad(2, 2), Bd(2, 1);
    Ad << 1.0, T, 0.0, 1.0;
    Bd << 0.5 * T * T, T;
    EXPECT_LT((d.Ad - Ad).cwiseAbs().maxCoeff(), 1e-12 * Ad.cwiseAbs().maxCoeff()) << T;
    EXPECT_LT((d.Bd - Bd).cwiseAbs().maxCoeff(), 1e-12 * Bd.cwiseAbs().maxCoeff()) << T;
  }
}

// A first-order lag block (the ARIS controller's fastest filter poles sit near
// 25 Hz): x' = a x + b u, y = c x + d u with a = -2 pi 25 rad/s.  Its ZOH block
// has Ad = e^{aT}, Bd = (e^{aT} - 1) b / a, C and D and the names unchanged.
TEST(Discretize, FirstOrderLagBlockIsAnalytic) {
  aris::Lti g;
  const double a = -kTwoPi * 25.0, b = 3.0e4;
  g.A = Eigen::MatrixXd::Constant(1, 1, a);
  g.B = Eigen::MatrixXd::Constant(1, 1, b);
  g.C = Eigen::MatrixXd::Constant(1, 1, -a / b);  // unit DC gain
  g.D = Eigen::MatrixXd::Constant(1, 1, 0.25);
  g.input_names = {"u"};
  g.output_names = {"y"};
  g.state_names = {"x"};
  for (double T : {1e-4, 1e-3, 0.01, 0.1}) {
    const aris::Lti d = aris::zoh(g, T);
    const double ad = std::exp(a * T), bd = std::expm1(a * T) / a * b;
    EXPECT_NEAR(d.A(0, 0), ad, 1e-12 * ad) << T;
    EXPECT_NEAR(d.B(0, 0), bd, 1e-12 * std::abs(bd)) << T;
    EXPECT_EQ(d.C(0, 0), g.C(0, 0));
    EXPECT_EQ(d.D(0, 0), g.D(0, 0));
    EXPECT_EQ(d.state_names, g.state_names);
    EXPECT_EQ(d.output_names, g.output_names);
    // z-plane pole e^{aT}
    EXPECT_NEAR(d.poles()(0).real(), ad, 1e-12);
  }
  EXPECT_THROW(aris::zoh(g, -1e-3), std::invalid_argument);
}

// The ARIS controller (74 states: filter poles near 25 Hz and up, position
// states near 0.01 Hz, entries spanning ~1e-3..1e9) at 1 kHz, the sample rate
// the discrete force element uses.  The balanced ZOH is exact by the semigroup
// property, Ad(2T) = Ad(T)^2, Bd(2T) = Ad(T) Bd(T) + Bd(T), to 1e-10 of the
// entries' size on the balanced scale; the unbalanced Pade of the plain
// augmented matrix (the textbook c2d) gives a controller response within
// 1e-6 dB and 1e-5 degrees of it from 0.001 Hz to 100 Hz.
TEST(Discretize, ArisControllerAtOneKilohertz) {
  const Mat6 M = rigid_body_mass_matrix(test::kMassSlug * test::kSlug, test::baseline_inertia_si());
  Mat6 K6 = Mat6::Zero();
  K6.diagonal() << test::baseline_ktr_si(), test::baseline_ktor_si();
  const Mat6 K_umb = transfer_to_origin(K6, test::baseline_d_si());
  const aris::ArisClosedLoop cl = aris::build_closed_loop(M, K_umb, 0.015, Vec3::Zero());
  const aris::Lti& k = cl.controller.ss;
  const double T = 1e-3;
  const aris::Lti d1 = aris::zoh(k, T), d2 = aris::zoh(k, 2 * T);
  const Eigen::VectorXd s = aris::balance_scaling(k.A);
  const auto Si = s.cwiseInverse().asDiagonal();
  const auto S = s.asDiagonal();
  const double e_ad = (Si * (d2.A - d1.A * d1.A) * S).cwiseAbs().maxCoeff();
  const double e_bd = (Si * (d2.B - (d1.A * d1.B + d1.B))).cwiseAbs().maxCoeff();
  const double n_ad = (Si * d2.A * S).cwiseAbs().maxCoeff(), n_bd = (Si * d2.B).cwiseAbs().maxCoeff();
  std::printf("ARIS controller (%d states) at 1 kHz: semigroup error Ad %.2e, Bd %.2e (relative, balanced)\n",
              k.states(), e_ad / n_ad, e_bd / n_bd);
  EXPECT_LT(e_ad, 1e-10 * n_ad);
  EXPECT_LT(e_bd, 1e-10 * n_bd);

  // the textbook ZOH: exp([A, B; 0, 0] T), unbalanced
  const int n = k.states(), m = k.inputs();
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(n + m, n + m);
  big.topLeftCorner(n, n) = k.A * T;
  big.topRightCorner(n, m) = k.B * T;
  const Eigen::MatrixXd e = big.exp();
  aris::Lti ref = k;
  ref.A = e.topLeftCorner(n, n);
  ref.B = e.topRightCorner(n, m);
  double worst_db = 0.0, worst_deg = 0.0;
  for (double f : {1e-3, 0.01, 0.1, 1.0, 10.0, 25.0, 100.0})
    for (int in : {0, 6})          // CM acceleration x, displacement x
      for (int out : {0, 8}) {     // actuator force 0, wrench Fx
        const std::complex<double> h = discrete_response(d1, f, T, in, out), hr = discrete_response(ref, f, T, in, out);
        worst_db = std::max(worst_db, std::abs(20.0 * std::log10(std::abs(h) / std::abs(hr))));
        worst_deg = std::max(worst_deg, std::abs(std::arg(h / hr)) * 180.0 / 3.141592653589793);
      }
  std::printf("ARIS controller at 1 kHz, balanced vs unbalanced ZOH: max %.2e dB, %.2e deg (0.001-100 Hz)\n",
              worst_db, worst_deg);
  EXPECT_LT(worst_db, 1e-6);
  EXPECT_LT(worst_deg, 1e-5);
}

// x' = a x + b u: Ad = e^{aT}, Bd = (e^{aT} - 1) b / a.
TEST(Discretize, ScalarIsAnalytic) {
  for (double a : {-0.7, 2.5, -250.0, -1e-6})
    for (double T : {0.013, 0.5}) {
      Eigen::MatrixXd A(1, 1), B(1, 1);
      A << a;
      B << 3.0;
      const aris::HoldStep d = aris::zoh(A, B, T);
      const double ad = std::exp(a * T), bd = std::expm1(a * T) * 3.0 / a;
      EXPECT_NEAR(d.Ad(0, 0), ad, 1e-13 * ad) << a << " " << T;  // e^{-125}: squarings, 1.5e-14
      EXPECT_NEAR(d.Bd(0, 0), bd, 1e-13 * std::abs(bd)) << a << " " << T;
    }
  // an integrator: Bd = b T
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(1, 1), B = Eigen::MatrixXd::Ones(1, 1);
  EXPECT_NEAR(aris::zoh(A, B, 0.25).Bd(0, 0), 0.25, 1e-16);
  EXPECT_THROW(aris::zoh(A, B, 0.0), std::invalid_argument);
  EXPECT_THROW(aris::zoh(Eigen::MatrixXd::Zero(2, 1), B, 0.1), std::invalid_argument);
}

// First-order hold on x' = a x + b u: a ramp u = t from x = 0 gives
// x(T) = b (e^{aT} - 1 - aT) / a^2 = Bd1 T, and Bd + Bd1 = (e^{aT} - 1) b / a.
TEST(Discretize, FirstOrderHoldScalarIsAnalytic) {
  for (double a : {-0.7, 2.5, -250.0})
    for (double T : {0.013, 0.5}) {
      Eigen::MatrixXd A(1, 1), B(1, 1);
      A << a;
      B << 3.0;
      const aris::HoldStep d = aris::foh(A, B, T);
      const double ad = std::exp(a * T), g0 = std::expm1(a * T) * 3.0 / a;
      const double g1 = 3.0 * (std::expm1(a * T) - a * T) / (a * a * T);
      EXPECT_NEAR(d.Ad(0, 0), ad, 1e-13 * ad) << a << " " << T;
      EXPECT_NEAR(d.Bd1(0, 0), g1, 1e-12 * std::abs(g1)) << a << " " << T;
      EXPECT_NEAR(d.Bd(0, 0) + d.Bd1(0, 0), g0, 1e-12 * std::abs(g0)) << a << " " << T;
    }
}

// Step response of the thesis's rigid-rack plant (M z'' + C z' + K z = F, the
// baseline rack), stepped 2000 times at 0.01 s from a non-zero state with a
// constant force, equals the continuous solution from the modal decomposition
// x(t) = V [e^{L t} V^-1 x0 + (e^{L t} - 1) L^-1 V^-1 B u] at every sample.
TEST(Discretize, StepResponseOfThesisPlantIsExact) {
  const Mat6 M = rigid_body_mass_matrix(test::kMassSlug * test::kSlug, test::baseline_inertia_si());
  Mat6 K6 = Mat6::Zero();
  K6.diagonal() << test::baseline_ktr_si(), test::baseline_ktor_si();
  const Mat6 K = transfer_to_origin(K6, test::baseline_d_si());
  const Mat6 C = modal_damping(M, K, 0.015);
  const aris::Lti p = aris::rack_plant(M, K, C, Vec3(0.5334, 0.484632, 0.966216));
  const Eigen::MatrixXd B = p.B.middleCols(6, 3);  // force at r_p
  Eigen::VectorXd u(3), x0 = Eigen::VectorXd::Zero(12);
  u << 1.0, -0.5, 2.0;                                    // N
  x0 << 1e-3, 0, -2e-3, 1e-3, 0, 0, 0, 1e-4, 0, 0, 0, -1e-4;
  const double dt = 0.01;
  const aris::HoldStep d = aris::zoh(p.A, B, dt);
  Eigen::ComplexEigenSolver<Eigen::MatrixXcd> es(p.A.cast<std::complex<double>>());
  const Eigen::MatrixXcd V = es.eigenvectors();
  const Eigen::VectorXcd L = es.eigenvalues();
  const Eigen::PartialPivLU<Eigen::MatrixXcd> Vi(V);
  const Eigen::VectorXcd m0 = Vi.solve(x0.cast<std::complex<double>>());
  const Eigen::VectorXcd mb = Vi.solve((B * u).cast<std::complex<double>>());
  Eigen::VectorXd x = x0;
  double worst = 0.0, scale = 0.0;
  for (int k = 1; k <= 2000; ++k) {
    x = d.Ad * x + d.Bd * u;
    const double t = k * dt;
    Eigen::VectorXcd m(12);
    for (int i = 0; i < 12; ++i) {
      const std::complex<double> e = std::exp(L(i) * t);
      m(i) = e * m0(i) + (e - 1.0) / L(i) * mb(i);
    }
    const Eigen::VectorXd xe = (V * m).real();
    worst = std::max(worst, (x - xe).cwiseAbs().maxCoeff());
    scale = std::max(scale, xe.cwiseAbs().maxCoeff());
  }
  std::printf("thesis plant, 2000 ZOH steps of 0.01 s: max |x - x_exact| = %.2e (max |x| %.2e, relative %.2e)\n",
              worst, scale, worst / scale);
  EXPECT_LT(worst, 1e-12 * scale);
}

// The ARIS closed loop (86 states, entries spanning many decades, poles up to
// ~400 rad/s): two steps of dt are one step of 2 dt, Ad(2dt) = Ad(dt)^2 and
// Bd(2dt) = Ad(dt) Bd(dt) + Bd(dt), to 1e-10 of the entries' size; and a
// decaying free response (every pole in the left half plane).
TEST(Discretize, ArisClosedLoopSemigroup) {
  const Mat6 M = rigid_body_mass_matrix(test::kMassSlug * test::kSlug, test::baseline_inertia_si());
  Mat6 K6 = Mat6::Zero();
  K6.diagonal() << test::baseline_ktr_si(), test::baseline_ktor_si();
  const Mat6 K_umb = transfer_to_origin(K6, test::baseline_d_si());
  const aris::ArisClosedLoop cl = aris::build_closed_loop(M, K_umb, 0.015, Vec3::Zero());
  const double dt = 0.01;
  const aris::HoldStep d1 = aris::zoh(cl.loop.A, cl.loop.B, dt), d2 = aris::zoh(cl.loop.A, cl.loop.B, 2 * dt);
  // compare on the balanced scale (states differ by orders of magnitude): D^-1 (.) D
  const Eigen::VectorXd s = aris::balance_scaling(cl.loop.A);
  const Eigen::MatrixXd e_ad = s.cwiseInverse().asDiagonal() * (d2.Ad - d1.Ad * d1.Ad) * s.asDiagonal();
  const Eigen::MatrixXd e_bd = s.cwiseInverse().asDiagonal() * (d2.Bd - (d1.Ad * d1.Bd + d1.Bd));
  const double n_ad = (s.cwiseInverse().asDiagonal() * d2.Ad * s.asDiagonal()).cwiseAbs().maxCoeff();
  const double n_bd = (s.cwiseInverse().asDiagonal() * d2.Bd).cwiseAbs().maxCoeff();
  std::printf("ARIS loop (%d states): semigroup error Ad %.2e, Bd %.2e (relative, balanced)\n",
              static_cast<int>(cl.loop.A.rows()), e_ad.cwiseAbs().maxCoeff() / n_ad,
              e_bd.cwiseAbs().maxCoeff() / n_bd);
  EXPECT_LT(e_ad.cwiseAbs().maxCoeff(), 1e-10 * n_ad);
  EXPECT_LT(e_bd.cwiseAbs().maxCoeff(), 1e-10 * n_bd);
  // spectral radius < 1: the discretised loop is stable like the continuous one
  Eigen::EigenSolver<Eigen::MatrixXd> es(d1.Ad, false);
  EXPECT_LT(es.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
}

// ---------------------------------------------------------------- phi functions

// Scalar: phi_1(z) = (e^z - 1) / z, phi_2 = (e^z - 1 - z) / z^2, phi_3 = (e^z - 1 - z - z^2/2) / z^3,
// for a slow, a stiff (-400) and a growing entry, and the half-step values.
TEST(PhiFunctions, ScalarIsAnalytic) {
  for (double a : {-0.3, -400.0, 2.0}) {
    const double h = 0.05;
    Eigen::MatrixXd A(1, 1);
    A << a;
    std::vector<Eigen::MatrixXd> phi, half;
    aris::phi_functions(A, h, 3, phi, &half);
    auto exact = [](double z, int k) {
      if (std::abs(z) < 1.0) {  // the series (the closed forms cancel there)
        double sum = 0.0, term = 1.0;
        for (int i = 2; i <= k; ++i) term /= i;
        for (int j = 0; j < 40; ++j) {
          sum += term;
          term *= z / (j + k + 1);
        }
        return sum;
      }
      if (k == 0) return std::exp(z);
      if (k == 1) return std::expm1(z) / z;
      if (k == 2) return (std::expm1(z) - z) / (z * z);
      return (std::expm1(z) - z - 0.5 * z * z) / (z * z * z);
    };
    for (int k = 0; k <= 3; ++k) {
      EXPECT_NEAR(phi[k](0, 0), exact(a * h, k), 1e-13 * std::abs(exact(a * h, k))) << "a " << a << " k " << k;
      EXPECT_NEAR(half[k](0, 0), exact(a * h / 2, k), 1e-13 * std::abs(exact(a * h / 2, k))) << "a " << a << " k " << k;
    }
  }
}

// On the stiff, badly scaled ARIS closed loop: h phi_1 and h phi_2 equal the
// first-order hold's integrals with B = I (foh: Bd + Bd1 = h phi_1, Bd1 = h phi_2),
// computed by the augmented exponential; and the step-doubling identity
// e^{2hA} = (e^{hA})^2 holds between two calls.
TEST(PhiFunctions, MatchTheFirstOrderHoldOnTheArisLoop) {
  const Mat6 M = rigid_body_mass_matrix(test::kMassSlug * test::kSlug, test::baseline_inertia_si());
  Mat6 K6 = Mat6::Zero();
  K6.diagonal() << test::baseline_ktr_si(), test::baseline_ktor_si();
  const Mat6 K_umb = transfer_to_origin(K6, test::baseline_d_si());
  const aris::ArisClosedLoop cl = aris::build_closed_loop(M, K_umb, 0.015, Vec3::Zero());
  const Eigen::MatrixXd& A = cl.loop.A;
  const int n = static_cast<int>(A.rows());
  const double h = 0.05;
  std::vector<Eigen::MatrixXd> phi, half;
  aris::phi_functions(A, h, 3, phi, &half);
  const aris::HoldStep f = aris::foh(A, Eigen::MatrixXd::Identity(n, n), h);
  const Eigen::VectorXd s = aris::balance_scaling(A);
  const auto Si = s.cwiseInverse().asDiagonal();
  const auto S = s.asDiagonal();
  auto rel = [&](const Eigen::MatrixXd& x, const Eigen::MatrixXd& ref) {
    return (Si * (x - ref) * S).cwiseAbs().maxCoeff() / (Si * ref * S).cwiseAbs().maxCoeff();
  };
  const double e0 = rel(phi[0], f.Ad), e1 = rel(h * phi[1], f.Bd + f.Bd1), e2 = rel(h * phi[2], f.Bd1);
  const double eh = rel(half[0] * half[0], phi[0]);
  std::printf("phi functions on the ARIS loop (%d states, h = 50 ms): vs foh %.2e %.2e %.2e, half-step %.2e\n", n,
              e0, e1, e2, eh);
  EXPECT_LT(e0, 1e-10);
  EXPECT_LT(e1, 1e-10);
  EXPECT_LT(e2, 1e-10);
  EXPECT_LT(eh, 1e-10);
  // phi_3 from its definition: phi_2(Z) = I / 2 + Z phi_3(Z)
  const Eigen::MatrixXd r3 = 0.5 * Eigen::MatrixXd::Identity(n, n) + h * A * phi[3];
  EXPECT_LT(rel(r3, phi[2]), 1e-9);
}
