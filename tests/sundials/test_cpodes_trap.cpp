// THE TRAP TEST (stack-notes trap 2).  libSimTKmath contains CPodes, an old
// SUNDIALS fork, and exports N_V*, Dense*, Band* under SUNDIALS 6's names.
// This executable links Simbody and libarisim_sundials.so (which carries its
// own, hidden SUNDIALS 6) and shows that
//   * our CVODE works before, after and interleaved with Simbody's CPodes,
//   * CPodes integrates a pendulum conserving energy in the same process,
//   * no SUNDIALS symbol is exported by libarisim_sundials.so (nm -D), and
//     the process-wide N_VNew_Serial is CPodes' copy in libSimTKmath.
#ifdef NDEBUG
#error "Simbody 3.7 from Debian needs -UNDEBUG (stack-notes trap 1): link arisim_simbody"
#endif

#include <dlfcn.h>
#include <link.h>
#include <gtest/gtest.h>

#include <Simbody.h>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "arisim/integrate/ode_solver.hpp"

namespace {

std::string sci(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

// -- our side: CVODE (BDF) and ARKODE on y' = -y, checked against e^-t -----
double run_ours(arisim::OdeMethod m) {
  arisim::OdeProblem p;
  p.n = 1;
  p.rhs = [](double, const double* y, double* yd) {
    yd[0] = -y[0];
    return 0;
  };
  p.atol = {1e-12};
  p.rtol = 1e-9;
  double y0 = 1.0, y = 0.0;
  arisim::OdeSolver s(m, p, 0.0, &y0);
  s.advance(10.0, &y);
  return std::abs(y - std::exp(-10.0)) / std::exp(-10.0);
}

// -- Simbody's side: a pendulum on Ground, integrated by CPodes -------------
struct Pendulum {
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::Force::Gravity gravity{forces, matter, -SimTK::YAxis, 9.81};
  SimTK::Body::Rigid body{SimTK::MassProperties(2.0, SimTK::Vec3(0), SimTK::UnitInertia(0.01))};
  SimTK::MobilizedBody::Pin pin{matter.Ground(), SimTK::Transform(SimTK::Vec3(0)), body,
                                SimTK::Transform(SimTK::Vec3(0, 1.5, 0))};
  SimTK::State state;
  std::unique_ptr<SimTK::CPodesIntegrator> integ;
  std::unique_ptr<SimTK::TimeStepper> stepper;
  double e0 = 0.0;

  Pendulum() {
    state = system.realizeTopology();
    pin.setOneQ(state, 0, 1.2);  // rad from the downward vertical
    pin.setOneU(state, 0, 0.5);  // rad/s
    integ = std::make_unique<SimTK::CPodesIntegrator>(system, SimTK::CPodes::BDF,
                                                      SimTK::CPodes::Newton);
    integ->setAccuracy(1e-10);
    integ->setInternalStepLimit(100000);
    stepper = std::make_unique<SimTK::TimeStepper>(system, *integ);
    stepper->initialize(state);
    e0 = energy();
  }
  double energy() const {
    SimTK::State s = integ->getState();
    system.realize(s, SimTK::Stage::Dynamics);
    return system.calcEnergy(s);
  }
  double angle() const { return pin.getOneQ(integ->getState(), 0); }
  double time() const { return integ->getTime(); }
  void step_to(double t) { stepper->stepTo(t); }
  double rel_energy_drift() const { return std::abs(energy() - e0) / std::abs(e0); }
};

std::string shell(const std::string& cmd) {
  std::string out;
  FILE* f = popen(cmd.c_str(), "r");
  if (!f) return out;
  char buf[4096];
  size_t k;
  while ((k = fread(buf, 1, sizeof buf, f)) > 0) out.append(buf, k);
  pclose(f);
  return out;
}

std::string library_of(void* addr) {
  Dl_info info{};
  if (addr && dladdr(addr, &info) && info.dli_fname) return info.dli_fname;
  return "";
}

}  // namespace

TEST(SundialsTrap, CvodeThenCPodesThenCvodeInOneProcess) {
  // 1. ours first (SUNDIALS 6 inside libarisim_sundials.so)
  const double err_before = run_ours(arisim::OdeMethod::CvodeBdf);
  EXPECT_LT(err_before, 1e-6);

  // 2. Simbody's CPodes on the pendulum
  Pendulum p;
  p.step_to(10.0);
  EXPECT_DOUBLE_EQ(p.time(), 10.0);
  EXPECT_GT(p.integ->getNumStepsTaken(), 50);
  EXPECT_LT(p.rel_energy_drift(), 1e-6) << "E0=" << p.e0 << " E=" << p.energy();
  RecordProperty("cpodes_energy_drift", sci(p.rel_energy_drift()));
  RecordProperty("cpodes_steps", p.integ->getNumStepsTaken());

  // 3. ours again, CVODE and both ARKODE steppers, CPodes still alive
  EXPECT_LT(run_ours(arisim::OdeMethod::CvodeBdf), 1e-6);
  EXPECT_LT(run_ours(arisim::OdeMethod::CvodeAdams), 1e-6);
  EXPECT_LT(run_ours(arisim::OdeMethod::ArkodeErk), 1e-6);
  EXPECT_LT(run_ours(arisim::OdeMethod::ArkodeDirk), 1e-6);
  RecordProperty("cvode_rel_err_before_cpodes", sci(err_before));
}

// Both integrators alive and stepping alternately, 1 s at a time.
TEST(SundialsTrap, CvodeAndCPodesInterleaved) {
  arisim::OdeProblem prob;
  prob.n = 2;  // harmonic oscillator x'' = -4 x
  prob.rhs = [](double, const double* y, double* yd) {
    yd[0] = y[1];
    yd[1] = -4.0 * y[0];
    return 0;
  };
  prob.atol = {1e-12, 1e-12};
  prob.rtol = 1e-10;
  const double y0[2] = {1.0, 0.0};
  double y[2];
  arisim::OdeSolver cvode(arisim::OdeMethod::CvodeBdf, prob, 0.0, y0);
  Pendulum pend;
  for (int k = 1; k <= 10; ++k) {
    const double t = k;
    pend.step_to(t);
    cvode.advance(t, y);
    ASSERT_NEAR(y[0], std::cos(2 * t), 1e-7) << "t=" << t;
    ASSERT_NEAR(y[1], -2 * std::sin(2 * t), 2e-7) << "t=" << t;
    ASSERT_LT(pend.rel_energy_drift(), 1e-6) << "t=" << t;
  }
  // The pendulum really swung (not stuck at its initial angle).
  EXPECT_GT(std::abs(pend.angle() - 1.2), 1e-3);
}

// Process-wide view: the global N_VNew_Serial (what CPodes' own calls bind
// to) is libSimTKmath's; SUNDIALS 6-only functions are not visible at all.
TEST(SundialsIsolation, GlobalSymbolsAreSimbodysOnly) {
  void* nv = dlsym(RTLD_DEFAULT, "N_VNew_Serial");
  ASSERT_NE(nv, nullptr) << "libSimTKmath should export CPodes' N_VNew_Serial";
  EXPECT_NE(library_of(nv).find("libSimTKmath"), std::string::npos) << library_of(nv);
  for (const char* name : {"CVodeCreate", "ARKStepCreate", "ERKStepCreate", "SUNContext_Create",
                           "SUNDenseMatrix", "SUNLinSol_Dense", "N_VGetLength_Serial"}) {
    EXPECT_EQ(dlsym(RTLD_DEFAULT, name), nullptr) << name << " is globally visible in "
                                                  << library_of(dlsym(RTLD_DEFAULT, name));
  }
  // Looked up in our library itself (and its dependencies): still nothing.
  void* self = dlopen(library_of(reinterpret_cast<void*>(&arisim::ode_method_names)).c_str(),
                      RTLD_NOW | RTLD_NOLOAD);
  ASSERT_NE(self, nullptr);
  for (const char* name : {"CVodeCreate", "CVode", "ARKStepEvolve", "SUNContext_Create"}) {
    EXPECT_EQ(dlsym(self, name), nullptr) << name;
  }
  dlclose(self);
}

// test_sundials loads libarisim_sundials.so before libSimTKmath;
// test_sundials_simbody_first (same sources) the other way round.
TEST(SundialsIsolation, LoadOrderIsAsIntended) {
  std::vector<std::string> libs;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        static_cast<std::vector<std::string>*>(data)->emplace_back(info->dlpi_name);
        return 0;
      },
      &libs);
  int ours = -1, simtk = -1;
  for (int i = 0; i < static_cast<int>(libs.size()); ++i) {
    if (ours < 0 && libs[i].find("libarisim_sundials") != std::string::npos) ours = i;
    if (simtk < 0 && libs[i].find("libSimTKmath") != std::string::npos) simtk = i;
  }
  ASSERT_GE(ours, 0);
  ASSERT_GE(simtk, 0);
#ifdef ARISIM_SIMBODY_FIRST
  EXPECT_LT(simtk, ours);
#else
  EXPECT_LT(ours, simtk);
#endif
  RecordProperty("load_order", ours < simtk ? "arisim_sundials first" : "SimTKmath first");
}

#if defined(ARISIM_SUNDIALS_LIB) && defined(ARISIM_NM)
// Static view: nm -D of the library lists no SUNDIALS symbol, defined or not.
TEST(SundialsIsolation, NmShowsNoSundialsSymbols) {
  const std::string lib = ARISIM_SUNDIALS_LIB;
  const std::string nm = ARISIM_NM;
  ASSERT_FALSE(nm.empty());
  const std::string all = shell(nm + " -D '" + lib + "'");
  ASSERT_NE(all.find("OdeSolver"), std::string::npos) << "nm failed or API not exported:\n"
                                                      << all;
  const std::string bad = shell(nm + " -D '" + lib +
                                "' | grep -E ' (N_V|Dense|Band|dense|band|CVode|ARKStep|ERKStep|"
                                "SUN|newDense|newBand|destroyMat)'");
  EXPECT_EQ(bad, "") << "SUNDIALS symbols in the dynamic table of " << lib;
  const std::string c_defined =
      shell(nm + " -D --defined-only '" + lib + "' | awk '$3 !~ /^_Z/'");
  EXPECT_EQ(c_defined, "") << "C symbols exported by " << lib;
}
#endif
