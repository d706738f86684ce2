// The schema table (scenario/schema.hpp) against the loader, the resolved JSON
// and the shipped scenarios, each direction driven by the table:
//   - every key of every shipped scenario is a table key;
//   - the loader rejects a key the table lacks, under every mapping of the table;
//   - the loader reads every key of the table (a value of the wrong shape there
//     is an error at that key), and an enum's choices are the table's;
//   - the resolved JSON of a scenario using every key holds exactly the table's
//     output keys, under every mapping and list.
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "arisim/scenario/scenario_json.hpp"
#include "arisim/scenario/templates.hpp"
#include "arisim/scenario/schema.hpp"
#include "test_support.hpp"

using namespace arisim;
using arisim::test::contains;
namespace fs = std::filesystem;

namespace {

// A scenario with an entry in every list and every optional block, so that
// every output key of the table appears in its resolved JSON.  The TF blocks
// use all three forms.
const char* kFull = R"(name: full
description: every block
duration: 10 s
orbit: {altitude: 400 km, eccentricity: 0.001, true_anomaly: 0.1 rad, mu: 3.986004418e14 m^3/s^2, earth_radius: 6378137 m}
terms: {tidal_gravity: true, centripetal: true, coriolis: false, tangential: true, gravity_gradient_torque: true,
        gravity_gradient_force: true, rotational_coupling: true, external_forces: true}
integrator: {method: dopri5, accuracy: 1e-8, length_scale: 1 mm, angle_scale: 1 mrad, time_scale: 1 s, max_step: 0.1 s}
output: {rate: 10 Hz, chunk: 64, specific_force: kinematic, checkpoint_interval: 5 s, accelerations: interpolated}
station:
  mode: free
  mass: 4e5 kg
  inertia: {diagonal: [1.02e8, 0.91e8, 1.64e8], unit: kg*m^2}
  attitude: [1 deg, 2 deg, 3 deg]
  attitude_control: {kp: {value: [1e6, 1e6, 1e6], unit: N*m/rad}, kd: {value: [1e8, 1e8, 1e8], unit: N*m*s/rad}}
  external_force: [0.1 N, 0, 0]
racks:
  - name: rack
    mass: 800 kg
    inertia: {value: [[250, 0, 0], [0, 260, 0], [0, 0, 110]], unit: kg*m^2}
    position: [0, 3 m, 1.5 m]
    attitude: [0, 0, 0.01 rad]
    external_force: [0, 0, 0]
    initial_offset: [1 mm, 0, 0]
    initial_rotation: [0, 1 mrad, 0]
    initial_velocity: [0, 0, 1e-4 m/s]
    initial_angular_velocity: [1e-5 rad/s, 0, 0]
umbilicals:
  - name: umb
    rack: rack
    point: [0, 0, -0.5 m]
    stiffness: {value: [[1000,0,0,0,0,0],[0,1000,0,0,0,0],[0,0,1000,0,0,0],[0,0,0,500,0,0],[0,0,0,0,500,0],[0,0,0,0,0,500]], units: si}
    damping_ratio: 0.02
    preload: station
    amplitude_dependence: {small_motion_factor: 2, transition: 1 mm, rotation_transition: 1 mrad}
disturbers:
  - {name: fan, body: rack, position: [0.1 m, 0, 0], axis: [0, 0, 1], speed: 600 rpm, imbalance_mass: 0.01 kg,
     eccentricity: 0.5 mm, rotor_mass: 2 kg, rotor_radius: 0.1 m, axial_inertia: 0.01 kg*m^2, transverse_inertia: 0.005 kg*m^2,
     phase: 0.1 rad, model: force}
disturbances:
  station:
    sines: [{kind: translation, axis: [1, 0, 0], amplitude: 1 ug, frequency: 0.1 Hz, phase: 0.2 rad}]
    random: [{kind: rotation, axis: [0, 1, 0], psd_frequency: [0.1 Hz, 1 Hz], psd_value: {value: [1e-12, 1e-12], unit: (rad/s^2)^2/Hz}, f_min: 0.1 Hz, f_max: 1 Hz,
              components: 10, seed: 3}]
    csv: {file: accel.csv, time_column: time, columns: [ax, ay, az], unit: ug}
  forces:
    - {name: exercise, body: rack, point: [0, 0, 0.1 m], direction: [0, 0, 1], shape: harmonics, frequency: 1.2 Hz,
       harmonics: [{amplitude: 0.05 N, phase: 0 rad}, {amplitude: 0.02 N, phase: 1 rad}], start: 0 s, ramp: 1 s, duration: 1 ms}
    - {name: push, body: rack, point: [0, 0, 0.1 m], direction: [0, 1, 0], shape: sine, amplitude: 0.1 N,
       frequency: 1 Hz, phase: 0.3 rad, start: 0 s, duration: 1 ms}
points:
  - {name: experiment, body: rack, position: [0.5 m, 0.5 m, 1 m]}
aris:
  enabled: true
  rack: rack
  loop_gain: 1
  target_frequency: 1.4 rad/s
  failed_actuators: [8]
  passive_stiffness: true
  controller:
    elliptic: {num: [3840], den: [1, 113.1, 3840]}
    accel_filter: {zeros: [], poles: [[-177.5 rad/s, 177.5 rad/s]], gain: 63167}
    accel_comp: {zeros: [-0.1 rad/s, -0.4 rad/s], poles: [-0.04 rad/s, -0.04 rad/s, -0.628 rad/s], gain: 20}
    lag: {num: [1], den: [1]}
    pos_analog: {elliptic: {order: 2, passband: 100 Hz, ripple: 0.5 dB, stopband: 40 dB}}
    pos_filter: {zeros: [], poles: [-0.0628 rad/s, -0.0628 rad/s], gain: 0.00394}
    actuator: {num: [1], den: [1]}
    pid: {p: 0.038, i: 0.018, d: 6, derivative_pole: 62.8 rad/s}
    pk: {mass: diagonal, zero: [[3, 4]]}
    cg: [0, 0, 0]
    accel_loop: true
    position_loop: true
    stiffness_compensation: true
    sample_rate: 1 kHz
  force_limit: 10 N
  record_states: false
  sensors:
    accelerometers: {location: heads, noise_density: 0, bias: 0, quantization: 0, seed: 1, noise_rate: 1 kHz}
)";

// kFull in a temporary folder next to its CSV file; the path to load it from.
// own_aris: the same with the ARIS block as the rack's own (racks[0].aris).
std::string full_path(bool own_aris = false) {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("arisim_schema_" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / "accel.csv") << "time,ax,ay,az\n0,0,0,0\n1,1,0,0\n2,0,1,0\n";
    const std::string full = kFull;
    std::ofstream(d / "full.yaml") << full;
    // move "aris:" (the last block) under the rack, without its rack: key
    const size_t a = full.find("\naris:\n") + 1;
    std::string block = full.substr(a + 6), own;
    block.erase(block.find("  rack: rack\n"), 13);
    for (size_t i = 0; i < block.size();) {
      const size_t e = block.find('\n', i);
      own += "    " + block.substr(i, e - i + 1);
      i = e + 1;
    }
    std::string text = full.substr(0, a);
    const std::string anchor = "    initial_angular_velocity: [1e-5 rad/s, 0, 0]\n";
    text.insert(text.find(anchor) + anchor.size(), "    aris:\n" + own);
    std::ofstream(d / "own_aris.yaml") << text;
    // a flexible station (station.nodes, station.modes)
    std::string flex = full;
    flex.replace(flex.find("  mode: free\n"), 13,
                 "  mode: flexible\n  nodes: [{name: site, position: [0 m, 3 m, 1.5 m]}]\n"
                 "  modes: [{frequency: 1 Hz, modal_mass: 1e4 kg, shape: {site: {translation: [0, 0, 1]}}}]\n");
    std::ofstream(d / "flex.yaml") << flex;
    return d;
  }();
  return (dir / (own_aris ? "own_aris.yaml" : "full.yaml")).string();
}

// The fixture that holds the key at `pattern`.
std::string fixture_for(const std::string& pattern) {
  if (pattern.rfind("station.nodes", 0) == 0 || pattern.rfind("station.modes", 0) == 0 ||
      pattern == "station.coupling" || pattern == "station.interface")
    return (fs::path(full_path()).parent_path() / "flex.yaml").string();
  return full_path(pattern.rfind("racks[].aris", 0) == 0);
}

bool is_block(const schema::Key& k) { return k.type == schema::Type::Mapping || k.type == schema::Type::List; }

// "racks[].aris.x" -> "racks[0].aris.x": the first entry of each list.
std::string concrete(const std::string& pattern) {
  std::string o;
  for (char c : pattern) o += c == ']' ? std::string("0]") : std::string(1, c);
  return o;
}

std::string leaf(const std::string& p) { return p.substr(p.find_last_of('.') == std::string::npos ? 0 : p.find_last_of('.') + 1); }
std::string parent(const std::string& p) {
  const size_t d = p.find_last_of('.');
  return d == std::string::npos ? "" : p.substr(0, d);
}

// For a key of a TF block's form ({num, den}, {zeros, poles, gain}, {elliptic})
// other than the form kFull's block uses: the block's path (the loader reports
// the mixed forms there first); else "".
std::string other_form_block(const std::string& at) {
  const size_t c = at.find("controller.");
  if (c == std::string::npos) return "";
  const size_t b0 = c + 11, b1 = at.find('.', b0);
  if (b1 == std::string::npos) return "";
  const std::string block = at.substr(b0, b1 - b0);
  const size_t k1 = at.find('.', b1 + 1);
  const std::string key = at.substr(b1 + 1, k1 == std::string::npos ? std::string::npos : k1 - b1 - 1);
  auto form_of_key = [](const std::string& k) -> std::string {
    if (k == "num" || k == "den") return "poly";
    if (k == "zeros" || k == "poles" || k == "gain") return "zpk";
    return k == "elliptic" ? "elliptic" : "";
  };
  const std::string block_form = block == "pos_analog"                                             ? "elliptic"
                                 : block == "accel_filter" || block == "accel_comp" || block == "pos_filter" ? "zpk"
                                                                                                   : "poly";
  const std::string f = form_of_key(key);
  return !f.empty() && f != block_form ? at.substr(0, b1) : "";
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& e : v) s += (s.empty() ? "" : ", ") + e;
  return s;
}

// The keys of a YAML mapping at `pattern`, recursively, must all be input keys of the table.
void check_yaml_keys(const YAML::Node& n, const std::string& pattern, const std::string& file) {
  ASSERT_TRUE(n.IsMap()) << file << ": " << pattern;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string p = (pattern.empty() ? "" : pattern + ".") + it->first.Scalar();
    const schema::Key* k = schema::find(p);
    ASSERT_NE(k, nullptr) << file << ": key '" << p << "' is not in the schema table";
    EXPECT_TRUE(k->in_yaml) << file << ": '" << p << "' is an output-only key";
    if (k->type == schema::Type::Mapping && it->second.IsMap()) check_yaml_keys(it->second, p, file);
    if (k->type == schema::Type::List && it->second.IsSequence())
      for (const auto& e : it->second) check_yaml_keys(e, p + "[]", file);
  }
}

// The keys of a JSON object at `pattern` must be exactly the table's output keys there.
void check_json_keys(const nlohmann::json& j, const std::string& pattern, std::set<std::string>& seen) {
  ASSERT_TRUE(j.is_object()) << pattern;
  std::vector<std::string> got;
  for (auto it = j.begin(); it != j.end(); ++it) got.push_back(it.key());
  std::vector<std::string> want = schema::json_children(pattern);
  std::sort(got.begin(), got.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(join(got), join(want)) << "JSON keys under '" << pattern << "' differ from the schema table";
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string p = (pattern.empty() ? "" : pattern + ".") + it.key();
    seen.insert(p);
    const schema::Key* k = schema::find(p);
    if (!k || p == "units") continue;  // units: a note of free text, not scenario keys
    if (k->type == schema::Type::Mapping && it->is_object()) check_json_keys(*it, p, seen);
    if (k->type == schema::Type::List) {
      EXPECT_TRUE(it->is_array()) << p;
      for (const auto& e : *it) check_json_keys(e, p + "[]", seen);
    }
  }
}

}  // namespace

TEST(Schema, TableIsWellFormed) {
  std::set<std::string> paths;
  for (const schema::Key& k : schema::keys()) {
    EXPECT_TRUE(paths.insert(k.path).second) << "duplicate key " << k.path;
    EXPECT_FALSE(k.description.empty()) << k.path;
    EXPECT_TRUE(k.in_yaml || k.in_json) << k.path;
    const std::string par = parent(k.path);
    if (!par.empty()) {
      const bool list_entry = par.size() > 2 && par.compare(par.size() - 2, 2, "[]") == 0;
      const schema::Key* pk = schema::find(list_entry ? par.substr(0, par.size() - 2) : par);
      ASSERT_NE(pk, nullptr) << k.path << ": no parent key";
      EXPECT_EQ(pk->type, list_entry ? schema::Type::List : schema::Type::Mapping) << k.path;
      EXPECT_LT(pk - &schema::keys()[0], &k - &schema::keys()[0]) << k.path << ": listed before its parent";
    }
    switch (k.type) {
      case schema::Type::Enum:
        EXPECT_GE(k.choices.size(), 2u) << k.path;
        EXPECT_NE(std::find(k.choices.begin(), k.choices.end(), k.default_text), k.choices.end())
            << k.path << ": default '" << k.default_text << "' is not a choice";
        break;
      case schema::Type::Number:
      case schema::Type::Vector3:
      case schema::Type::Matrix3:
      case schema::Type::NumberList:
        EXPECT_FALSE(k.dims.empty()) << k.path << ": a quantity without a dimension";
        break;
      case schema::Type::Matrix6: EXPECT_EQ(k.dims.size(), 4u) << k.path; break;
      default: EXPECT_TRUE(k.dims.empty()) << k.path; break;
    }
    for (const auto& e : k.excludes) {
      const schema::Key* o = schema::find((par.empty() ? "" : par + ".") + e);
      ASSERT_NE(o, nullptr) << k.path << " excludes an unknown key " << e;
      EXPECT_NE(std::find(o->excludes.begin(), o->excludes.end(), leaf(k.path)), o->excludes.end())
          << k.path << " and " << e << " must exclude each other";
    }
  }
  // defaults printed from the specs (scenario.hpp)
  EXPECT_EQ(schema::find("integrator.accuracy")->default_text, "1e-09");
  EXPECT_EQ(schema::find("output.rate")->default_text, "100 Hz");
  EXPECT_EQ(schema::find("station.mass")->default_text, "400000 kg");
  EXPECT_EQ(schema::unit_of("umbilicals[].stiffness"), "N/m");
  EXPECT_EQ(schema::unit_text(units::kPsdAccel), "(m/s^2)^2/Hz");
  EXPECT_EQ(schema::pattern_of("racks[12].aris.controller.lag"), "racks[].aris.controller.lag");
}

TEST(Schema, ShippedScenarioKeysAreInTable) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(std::string(ARISIM_SOURCE_DIR) + "/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const YAML::Node root = YAML::LoadFile(e.path().string());
    if (root["study"]) continue;  // a sweep specification, not a scenario
    check_yaml_keys(root, "", e.path().filename().string());
    ++n;
  }
  check_yaml_keys(YAML::LoadFile(full_path()), "", "full.yaml");
  check_yaml_keys(YAML::LoadFile(full_path(true)), "", "own_aris.yaml");
  EXPECT_GE(n, 8);
}

TEST(Schema, LoaderRejectsKeysTheTableLacks) {
  ASSERT_NO_THROW(load_scenario(full_path()));
  ASSERT_NO_THROW(load_scenario(full_path(true)));
  int n = 0;
  for (const schema::Key& k : schema::keys()) {
    if (!k.in_yaml || !is_block(k)) continue;
    const std::string at = concrete(k.type == schema::Type::List ? k.path + "[]" : k.path);
    if (!other_form_block(at).empty()) continue;  // the mixed forms are reported first
    const std::string key = at + ".not_a_key";
    try {
      load_scenario(fixture_for(k.path), {key + "=1"});
      ADD_FAILURE() << "the loader accepts '" << key << "'";
    } catch (const InputError& e) {
      EXPECT_EQ(e.key, key) << e.what();
      EXPECT_TRUE(contains(e.reason, "unknown key 'not_a_key'")) << e.what();
    }
    ++n;
  }
  const InputError top = test::load_error(test::kMinimal, {"not_a_key=1"});
  EXPECT_EQ(top.key, "not_a_key");
  EXPECT_GE(n, 20);
}

TEST(Schema, LoaderReadsEveryTableKey) {
  int n = 0;
  for (const schema::Key& k : schema::keys()) {
    if (!k.in_yaml) continue;
    const std::string at = concrete(k.path);
    // A mapping where the value belongs: wrong for every type (a mapping's probe is an unknown key).
    try {
      load_scenario(fixture_for(k.path), {at + "={schema_probe: [1, 2]}"});
      ADD_FAILURE() << "the loader ignores '" << at << "' (a mapping there is accepted)";
    } catch (const InputError& e) {
      // at the key or below it; or, for one of several forms (altitude | semi_major_axis,
      // the TF blocks' forms), at its parent with a reason naming it
      const bool at_key = e.key == at || e.key.rfind(at + ".", 0) == 0;
      // one of alternative or paired keys (altitude | semi_major_axis, k_translation + k_rotation):
      // reported at the parent or at a sibling, naming it
      const bool names_it = (e.key == parent(at) || parent(e.key) == parent(at)) && contains(e.reason, leaf(at));
      const std::string block = other_form_block(at);
      const bool mixed_forms = !block.empty() && e.key == block && contains(e.reason, "give one of");
      EXPECT_TRUE(at_key || names_it || mixed_forms) << at << ": " << e.what();
    }
    ++n;
  }
  EXPECT_GT(n, 150);
}

TEST(Schema, EnumChoicesAreTheTables) {
  for (const schema::Key& k : schema::keys()) {
    if (k.type != schema::Type::Enum) continue;
    const std::string at = concrete(k.path);
    try {
      load_scenario(fixture_for(k.path), {at + "=not_a_choice"});
      ADD_FAILURE() << at;
    } catch (const InputError& e) {
      EXPECT_EQ(e.key, at);
      EXPECT_TRUE(contains(e.reason, "is not one of: " + join(k.choices))) << e.what();
    }
    for (const auto& c : k.choices) {  // accepted (a consequence elsewhere, e.g. a sine's unit for its kind, may fail)
      try {
        load_scenario(fixture_for(k.path), {at + "=" + c});
      } catch (const InputError& e) {
        EXPECT_NE(e.key, at) << e.what();
      }
    }
  }
}

TEST(Schema, ResolvedJsonHoldsExactlyTheOutputKeys) {
  const nlohmann::json j = nlohmann::json::parse(scenario_to_json(load_scenario(full_path())));
  std::set<std::string> seen;
  check_json_keys(j, "", seen);
  // a rack's own ARIS resolves to the same object as the top-level form
  const nlohmann::json own = nlohmann::json::parse(scenario_to_json(load_scenario(full_path(true))));
  EXPECT_EQ(own["aris"], j["aris"]);
  // several ARIS: a list of such objects
  const nlohmann::json two =
      nlohmann::json::parse(scenario_to_json(load_scenario(std::string(ARISIM_SOURCE_DIR) + "/scenarios/two_aris_racks.yaml")));
  ASSERT_TRUE(two["aris"].is_array());
  EXPECT_EQ(two["aris"].size(), 2u);
  for (const auto& a : two["aris"]) check_json_keys(a, "aris", seen);
  for (const schema::Key& k : schema::keys()) {
    if (!k.in_json) continue;
    EXPECT_TRUE(seen.count(k.path)) << "'" << k.path << "' is not in the resolved JSON of a scenario that uses every block";
  }
}

TEST(Schema, ReferenceNamesEveryKey) {
  const std::string md = schema::schema_reference_markdown();
  for (const schema::Key& k : schema::keys()) {
    std::string p = k.path;
    if (p.rfind("racks[].aris.", 0) == 0) p = p.substr(8);  // a rack's own ARIS: the keys of aris
    EXPECT_TRUE(contains(md, "| `" + p + "` |")) << k.path;
  }
  EXPECT_TRUE(contains(md, "| `racks[].mass` | number | mass: kg, slug, g, lbm | required | rack mass [kg] |")) << md;
  EXPECT_TRUE(contains(md, "| `integrator.method` | enum | dopri5 \\| rkm \\| cpodes")) << md;
  EXPECT_TRUE(contains(md, "| `umbilicals[].stiffness` | matrix6 | stiffness (force/length): N/m, lbf/ft;")) << md;
  EXPECT_TRUE(contains(md, "| `bare_numbers` | enum | none \\| si | none |")) << md;
  EXPECT_TRUE(contains(md, "\n## `aris`\n")) << md;
  EXPECT_TRUE(contains(md, "## The CSV input")) << md;
  EXPECT_TRUE(contains(md, "## Sweep files")) << md;
}

namespace {

// The key rows of docs/scenario-reference.md's scenario tables: pattern -> output only.
std::map<std::string, bool> reference_rows(const std::string& md) {
  std::map<std::string, bool> rows;
  std::istringstream in(md.substr(0, md.find("\n## The CSV input")));
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const size_t e = line.find("` |", 3);
    rows[line.substr(3, e - 3)] = contains(line, "*(output)*");
  }
  return rows;
}

std::string reference_file() {
  std::ifstream in(std::string(ARISIM_SOURCE_DIR) + "/docs/scenario-reference.md");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Every key path of a file the loader accepted (descending into the blocks and
// lists of the table), as a reference pattern (a rack's ARIS: the aris keys).
void collect_keys(const YAML::Node& n, const std::string& pattern, std::set<std::string>& out) {
  if (!n.IsMap()) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const std::string p = (pattern.empty() ? "" : pattern + ".") + it->first.Scalar();
    out.insert(p.rfind("racks[].aris.", 0) == 0 ? p.substr(8) : p);
    const schema::Key* k = schema::find(p);
    if (k && k->type == schema::Type::Mapping) collect_keys(it->second, p, out);
    if (k && k->type == schema::Type::List && it->second.IsSequence())
      for (const auto& e : it->second) collect_keys(e, p + "[]", out);
  }
}

}  // namespace

// docs/scenario-reference.md is the generated reference, character for character.
TEST(Reference, CheckedInFileIsTheGeneratedText) {
  const std::string file = reference_file();
  ASSERT_FALSE(file.empty()) << "docs/scenario-reference.md is missing";
  EXPECT_TRUE(file == schema::schema_reference_markdown())
      << "docs/scenario-reference.md differs from the generated reference: regenerate it with\n"
         "  build/arisim keys --markdown > docs/scenario-reference.md";
}

// Reference -> loader: every input key of the reference is read by the loader
// (setting it is never answered with "unknown key").
TEST(Reference, LoaderAcceptsEveryKeyOfTheReference) {
  const auto rows = reference_rows(reference_file());
  ASSERT_GT(rows.size(), 150u);
  int n = 0;
  for (const auto& [pattern, output_only] : rows) {
    for (const bool own : {false, true}) {
      const std::string p = own ? (pattern.rfind("aris.", 0) == 0 && pattern != "aris.rack" ? "racks[]." + pattern : "")
                                : pattern;
      if (p.empty()) continue;
      const std::string at = concrete(p);
      try {
        load_scenario(full_path(own), {at + "={schema_probe: [1, 2]}"});
      } catch (const InputError& e) {
        const bool unknown = contains(e.reason, "unknown key '" + leaf(at) + "'") && e.key == at;
        EXPECT_EQ(unknown, output_only) << at << (output_only ? ": an output-only key is accepted as input"
                                                              : ": the reference lists a key the loader lacks")
                                        << "\n" << e.what();
      }
      ++n;
    }
  }
  EXPECT_GT(n, 200);
}

// Loader -> reference: every key of every file the loader accepts here (the
// fixture using every block, its rack's-own-ARIS form, the shipped scenarios
// and the templates) is in the reference.
TEST(Reference, ReferenceHasEveryKeyTheLoaderAccepts) {
  const auto rows = reference_rows(reference_file());
  std::vector<std::string> files = {full_path(false), full_path(true)};
  for (const auto& e : fs::directory_iterator(std::string(ARISIM_SOURCE_DIR) + "/scenarios"))
    if (e.path().extension() == ".yaml" && e.path().filename().string().rfind("study_", 0) != 0)
      files.push_back(e.path().string());
  std::vector<std::string> texts;
  for (const auto& f : files) {
    (void)load_scenario(f);  // the loader accepts it
    texts.push_back(YAML::Dump(YAML::LoadFile(f)));
  }
  for (const auto& name : scenario_template_names()) {
    (void)load_scenario_text(scenario_template(name), name + ".yaml");
    texts.push_back(scenario_template(name));
  }
  std::set<std::string> used;
  for (const auto& t : texts) collect_keys(YAML::Load(t), "", used);
  for (const auto& k : used) EXPECT_TRUE(rows.count(k)) << "the loader accepts '" << k << "', the reference lacks it";
  EXPECT_GT(used.size(), 150u);
}
