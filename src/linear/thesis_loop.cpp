// The thesis closed loop: see include/arisim/linear/thesis_loop.hpp.
#include "arisim/linear/thesis_loop.hpp"

#include "arisim/error.hpp"

namespace arisim::linear {

const ArisSpec* enabled_rack_aris(const Scenario& sc, int rack_index) {
  if (rack_index < 0 || rack_index >= static_cast<int>(sc.racks.size())) return nullptr;
  const ArisSpec* a = find_aris(sc, sc.racks[rack_index].name);
  return a && a->enabled ? a : nullptr;
}

namespace {
// The thesis plant with the actuator wrench at the CM appended as inputs 9-14.
aris::Lti plant_with_wrench(const ThesisModel& tm) {
  const aris::Lti& p = tm.ss;
  const Eigen::Index n = p.A.rows(), nu = p.B.cols(), ny = p.C.rows();
  const Mat6 Minv = tm.M.inverse();
  aris::Lti g;
  g.A = p.A;
  g.B = Eigen::MatrixXd::Zero(n, nu + 6);
  g.B.leftCols(nu) = p.B;
  g.B.block(6, nu, 6, 6) = Minv;  // z'' rows (states 6-11)
  g.C = p.C;
  g.D = Eigen::MatrixXd::Zero(ny, nu + 6);
  g.D.leftCols(nu) = p.D;
  g.D.block(0, nu, 6, 6) = Minv;  // rack.accel, rack.angaccel: x'' += M^-1 w
  return g;
}
}  // namespace

ThesisClosedLoop thesis_closed_loop(const Scenario& sc, int rack_index, const ThesisOptions& options,
                                    const std::optional<Mat6>& K_umb_plant) {
  ThesisClosedLoop cl;
  cl.thesis = build_thesis_model(sc, rack_index, options);  // checks the index
  const ArisSpec* a = enabled_rack_aris(sc, rack_index);
  if (!a)
    throw InputError(sc.source_file, 0, "aris",
                     "the closed loop needs an enabled ARIS on rack '" + sc.racks[rack_index].name + "'");
  cl.setup = build_aris_setup(sc, *a);
  ThesisModel& tm = cl.thesis;
  tm.K_act = cl.setup.K - cl.setup.K_umb;  // K_act when passive_stiffness, else 0
  if (K_umb_plant) tm.K_umb = *K_umb_plant;
  tm.ss = make_state_space(tm);
  cl.K_plant = tm.K_umb + tm.K_act;
  cl.C = tm.C_umb;

  aris::ArisClosedLoop& L = cl.loop;
  L.M = tm.M;
  L.K_umb = tm.K_umb;
  L.K = cl.K_plant;
  L.C = cl.C;
  L.geometry = cl.setup.geometry;
  L.controller = cl.setup.controller;
  L.plant = plant_with_wrench(tm);
  L.loop = aris::connect_aris(L.plant, L.controller);

  const Eigen::Index nu = tm.ss.B.cols(), ny = tm.ss.C.rows();
  cl.ss.A = L.loop.A;
  cl.ss.B = L.loop.B.leftCols(nu);
  cl.ss.C = L.loop.C.topRows(ny);
  cl.ss.D = L.loop.D.topLeftCorner(ny, nu);
  cl.ss.input_names = tm.ss.input_names;
  cl.ss.output_names = tm.ss.output_names;
  cl.ss.state_names = tm.ss.state_names;
  for (int i = 0; i < L.controller.ss.states(); ++i) cl.ss.state_names.push_back("aris." + std::to_string(i));
  return cl;
}

aris::Lti thesis_system(const Scenario& sc, int rack_index, const ThesisOptions& options, bool open_loop) {
  if (!open_loop && enabled_rack_aris(sc, rack_index)) return thesis_closed_loop(sc, rack_index, options).ss;
  return build_thesis_model(sc, rack_index, options).ss;
}

}  // namespace arisim::linear
