#include "arisim/model/aris_stability.hpp"

#include <cmath>
#include <cstdio>

#include "arisim/aris/controller.hpp"
#include "arisim/error.hpp"
#include "arisim/model/aris_force.hpp"

namespace arisim {

LoopStability aris_loop_stability(const Scenario& sc, const ArisSpec& a) {
  const ArisSetup setup = build_aris_setup(sc, a);
  const aris::ArisClosedLoop cl = aris::close_aris_loop(setup.M, setup.K_umb, setup.K, setup.C_umb, Vec3::Zero(),
                                                        setup.geometry, setup.controller);
  const double fs = setup.controller.spec.sample_rate;
  Eigen::VectorXcd p;
  LoopStability r;
  if (fs > 0.0) {
    // the discrete loop: z-plane poles mapped to s = ln(z) / T (|z| < 1 <=> Re s < 0)
    const aris::Lti d = aris::discrete_aris_loop(cl, 1.0 / fs);
    const Eigen::VectorXcd z = d.poles();
    p.resize(z.size());
    for (Eigen::Index i = 0; i < z.size(); ++i) p[i] = std::log(z[i]) * fs;
    r.states = d.states();
  } else {
    p = cl.loop.poles();
    r.states = cl.loop.states();
  }
  r.max_real = -INFINITY;
  for (Eigen::Index i = 0; i < p.size(); ++i)
    if (p[i].real() > r.max_real) {
      r.max_real = p[i].real();
      r.pole = p[i];
    }
  r.frequency_hz = std::abs(r.pole.imag()) / (2.0 * 3.14159265358979323846);
  // a pole counts as unstable when its real part is positive beyond rounding
  // (the balanced eigenvalues of the ~90-state loop are good to ~1e-9 relative)
  const double tol = 1e-9 * std::max(1.0, std::abs(r.pole));
  r.stable = r.max_real < tol;
  char mode[64] = "continuous";
  if (fs > 0.0) std::snprintf(mode, sizeof mode, "discrete at %g Hz", fs);
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "ARIS closed loop (rigid-rack linearisation, %s, %d states) is %s: largest real part %.6g 1/s "
                "(pole %.6g %+.6gi rad/s, mode at %.6g Hz)",
                mode, r.states,
                r.stable ? "stable" : "UNSTABLE", r.max_real, r.pole.real(), r.pole.imag(), r.frequency_hz);
  r.message = buf;
  return r;
}

LoopStability aris_loop_stability(const Scenario& sc) {
  const std::vector<const ArisSpec*> on = enabled_aris(sc);
  if (on.empty()) throw InputError(sc.source_file, 0, "aris", "no enabled ARIS (aris: enabled: true)");
  LoopStability worst;
  bool all_stable = true;
  for (size_t k = 0; k < on.size(); ++k) {
    LoopStability r = aris_loop_stability(sc, *on[k]);
    all_stable = all_stable && r.stable;
    if (on.size() > 1) r.message = "rack '" + on[k]->rack + "': " + r.message;
    if (k == 0 || r.max_real > worst.max_real) {
      if (k > 0) r.message += "; " + worst.message;
      worst = r;
    } else {
      worst.message += "; " + r.message;
    }
  }
  worst.stable = all_stable;
  return worst;
}

}  // namespace arisim
