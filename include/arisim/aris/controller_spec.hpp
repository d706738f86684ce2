// Every block of the ARIS controller as plain data (thesis Sec. 8.3, App. E),
// with the thesis's readings as defaults.  Kept apart from controller.hpp (and
// free of its classes) so that the scenario (ArisSpec::controller) can hold one
// without the geometry or the LTI toolkit: build_controller (aris/controller.hpp)
// turns each TfSpec into a TransferFunction (aris::transfer_function).
// docs/aris.md lists each block, its source and the OCR caveats.
#pragma once

#include <Eigen/Dense>

#include <complex>
#include <string>
#include <utility>
#include <vector>

namespace arisim::aris {

// One SISO block as the scenario gives it: the polynomial form num(s)/den(s)
// (coefficients highest power first), or, when zpk, the zero-pole-gain form
// k prod(s - z) / prod(s - p) (kept as roots: the polynomial form of a
// high-order filter loses accuracy near its poles).
struct TfSpec {
  std::vector<double> num{1.0}, den{1.0};
  bool zpk = false;
  std::vector<std::complex<double>> zeros, poles;
  double gain = 1.0;
  std::string name;
};

inline TfSpec tf_poly(std::vector<double> num, std::vector<double> den, std::string name = "") {
  TfSpec t;
  t.num = std::move(num);
  t.den = std::move(den);
  t.name = std::move(name);
  return t;
}
inline TfSpec tf_zpk(std::vector<std::complex<double>> zeros, std::vector<std::complex<double>> poles, double k,
                     std::string name = "") {
  TfSpec t;
  t.zpk = true;
  t.zeros = std::move(zeros);
  t.poles = std::move(poles);
  t.gain = k;
  t.name = std::move(name);
  return t;
}
// (s + a)(s + b)... helper: roots -a, -b, ... scaled by k.
inline TfSpec tf_zpk_real(const std::vector<double>& zeros_neg, const std::vector<double>& poles_neg, double k,
                          std::string name = "") {
  std::vector<std::complex<double>> z, p;
  for (double a : zeros_neg) z.emplace_back(-a, 0.0);
  for (double a : poles_neg) p.emplace_back(-a, 0.0);
  return tf_zpk(std::move(z), std::move(p), k, std::move(name));
}

// aris.controller.pk.mass: the mass the stiffness compensation uses.
enum class PkMass {
  Diagonal,  // pk_ii = w^2 M_ii - K_ii (thesis code)
  Full,      // pk = w^2 M - K
};

// Every block as data, defaults = the thesis baseline (production, robust) controller.
struct ArisControllerSpec {
  // Elliptic-filter approximation (x8) [read: 3840/(s^2+113.1 s+3840); the other
  // reading 3.84e5/(s^2+1131 s+3.84e5)].
  TfSpec elliptic = tf_poly({3840.0}, {1.0, 113.1, 3840.0}, "elliptic_approx");
  // Adjustable second-order filter at 40 Hz (x8).  RME robust: 2524/(s^2+71 s+2524).
  TfSpec accel_filter = tf_poly({63167.0}, {1.0, 355.0, 63167.0}, "accel_filter_40hz");
  // Acceleration compensator (x6) [read]: 20 (s+0.1)(s+0.4)/((s+0.04)^2 (s+0.628)).
  TfSpec accel_comp = tf_zpk_real({0.1, 0.4}, {0.04, 0.04, 0.628}, 20.0, "accel_comp");
  // Lag filter downstream of the compensator (x6): the RME high-gain variant
  // has one, its coefficients are [lost] in the OCR; unity by default.
  TfSpec lag = tf_poly({1.0}, {1.0}, "lag");
  double loop_gain = 1.0;  // aris.loop_gain [-]: 1 production/robust, 2 RME high gain
  // Position analog filters (x8) [lost]: unity.
  TfSpec pos_analog = tf_poly({1.0}, {1.0}, "pos_analog");
  // Position filter (x6): 0.00394/(s+0.0628)^2 (DC gain 0.99903 as read).
  TfSpec pos_filter = tf_zpk_real({}, {0.0628, 0.0628}, 0.00394, "pos_filter");
  // PID (x6) [read]: P + I/s + D s/(1 + s/deriv_pole).
  double kp = 0.038, ki = 0.018, kd = 6.0;
  double deriv_pole = 2.0 * 3.14159265358979323846 * 10.0;  // [rad/s] derivative filter (ours)
  // Actuator dynamics (x8): unity (the thesis's placeholder identity).
  TfSpec actuator = tf_poly({1.0}, {1.0}, "actuator");
  // Stiffness compensation: pk = -K off the diagonal, pk_ii = w^2 M_ii - K_ii.
  double pk_omega = 1.4;              // aris.target_frequency [rad/s] [read]
  PkMass pk_mass = PkMass::Diagonal;  // aris.controller.pk.mass
  std::vector<std::pair<int, int>> pk_zero;  // entries forced to 0 (RME: (3,4),(3,5),(4,3),(4,5))
  bool stiffness_compensation = true;
  bool position_loop = true;
  bool accel_loop = true;
  // CG decoupling (ctm): CM minus rack-centre origin [m]; baseline 0.  RME:
  // (0.015, 0.02, -0.065) ft [read: sign of cgz].
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();
  // Sample rate of the digital controller [Hz]; 0 = continuous time.
  double sample_rate = 0.0;
};

}  // namespace arisim::aris
