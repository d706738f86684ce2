// The scenario's enumerated keys (scenario/enums.hpp): each enum's one table
// holds every value once, the schema key takes its choices from it, and every
// value goes text -> enum (the loader) -> text (the resolved JSON, to_string)
// unchanged; a value outside the table is refused as FILE:LINE: KEY: REASON
// with the allowed values listed.
#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "arisim/json/json.hpp"
#include "arisim/scenario/enums.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/scenario/scenario_json.hpp"
#include "arisim/scenario/schema.hpp"
#include "test_support.hpp"

using namespace arisim;

namespace {

// Every enumerator 0..n-1 appears once in E's table, with a distinct text, and
// text -> enum -> text is the identity.
template <class E>
void check_table(int n, const char* what) {
  const auto& t = enum_names<E>();
  ASSERT_EQ(static_cast<int>(t.size()), n) << what << ": a value without a text, or a stray row";
  std::set<int> values;
  std::set<std::string> texts;
  for (const auto& row : t) {
    values.insert(static_cast<int>(row.value));
    texts.insert(row.text);
    EXPECT_EQ(to_string(row.value), row.text) << what;
    const auto back = enum_from_string<E>(row.text);
    ASSERT_TRUE(back.has_value()) << what << " " << row.text;
    EXPECT_EQ(*back, row.value) << what << " " << row.text;
    EXPECT_EQ(to_string(*back), std::string(row.text)) << what;
  }
  EXPECT_EQ(values.size(), t.size()) << what << ": a value listed twice";
  EXPECT_EQ(texts.size(), t.size()) << what << ": a text listed twice";
  for (int i = 0; i < n; ++i) EXPECT_EQ(values.count(i), 1u) << what << ": enumerator " << i << " has no text";
  EXPECT_FALSE(enum_from_string<E>("no_such_value").has_value()) << what;
  EXPECT_FALSE(enum_from_string<E>("").has_value()) << what;
}

// A scenario with every enumerated key, each set from `value` (the key's text
// in the file, or its default when value returns ""), and the 1-based line of
// each key.
struct Text {
  std::string yaml;
  std::map<std::string, int> line;  // schema pattern -> line
};

Text scenario_text(const std::function<std::string(const std::string&)>& value) {
  Text t;
  std::vector<std::string> lines;
  const auto put = [&](const std::string& l) { lines.push_back(l); };
  // a key's line, with its value (or the default from the schema table)
  const auto key = [&](const std::string& indent, const std::string& leaf, const std::string& pattern) {
    std::string v = value(pattern);
    if (v.empty()) v = schema::find(pattern)->default_text;
    put(indent + leaf + ": " + v);
    t.line[pattern] = static_cast<int>(lines.size());
    return v;
  };
  put("name: t");
  put("orbit:");
  put("  altitude: 400 km");
  put("racks:");
  put("  - name: rack");
  put("    mass: 800 kg");
  put("    inertia: [[250 kg*m^2, 0, 0], [0, 260 kg*m^2, 0], [0, 0, 110 kg*m^2]]");
  put("integrator:");
  key("  ", "method", "integrator.method");
  put("output:");
  key("  ", "specific_force", "output.specific_force");
  key("  ", "accelerations", "output.accelerations");
  put("station:");
  if (key("  ", "mode", "station.mode") == "flexible") {  // a flexible station needs a node and a mode
    put("  nodes: [{name: site, position: [0 m, 0 m, 0 m]}]");
    put("  modes: [{frequency: 1 Hz, modal_mass: 1e4 kg, shape: {site: {translation: [0, 0, 1]}}}]");
  }
  put("umbilicals:");
  put("  - rack: rack");
  put("    k_translation: [10 N/m, 10 N/m, 10 N/m]");
  put("    k_rotation: [10 N*m/rad, 10 N*m/rad, 10 N*m/rad]");
  key("    ", "preload", "umbilicals[].preload");
  put("disturbers:");
  put("  - name: fan");
  put("    speed: 1 Hz");
  put("    imbalance_mass: 0.01 kg");
  put("    eccentricity: 1 mm");
  key("    ", "model", "disturbers[].model");
  put("disturbances:");
  put("  station:");
  put("    sines:");
  const std::string sk = key("      - ", "kind", "disturbances.station.sines[].kind");
  put(std::string("        amplitude: 1e-6 ") + (sk == "rotation" ? "rad/s^2" : "m/s^2"));
  put("        frequency: 0.1 Hz");
  put("    random:");
  const std::string rk = key("      - ", "kind", "disturbances.station.random[].kind");
  put("        psd_frequency: [0.1 Hz, 1 Hz]");
  const std::string pu = rk == "rotation" ? " rad^2/s^4/Hz" : " m^2/s^4/Hz";
  put("        psd_value: [1e-12" + pu + ", 1e-12" + pu + "]");
  put("  forces:");
  const std::string fs = key("    - ", "shape", "disturbances.forces[].shape");
  if (fs == "harmonics") put("      harmonics: [{amplitude: 1 N, phase: 0 rad}]");
  else put(std::string("      amplitude: 1 ") + (fs == "impulse" ? "N*s" : "N"));
  put("      frequency: 1 Hz");
  put("aris:");
  put("  enabled: true");
  put("  rack: rack");
  put("  controller:");
  put("    pk:");
  key("      ", "mass", "aris.controller.pk.mass");
  put("  sensors:");
  put("    accelerometers:");
  key("      ", "location", "aris.sensors.accelerometers.location");
  for (const auto& l : lines) t.yaml += l + "\n";
  return t;
}

// One enumerated key: its schema pattern, its enum's texts, the loaded value's
// text (through to_string) and the resolved JSON's.
struct EnumKey {
  const char* pattern;
  std::vector<std::string> texts;
  std::function<std::string(const Scenario&)> loaded;
  std::function<std::string(const json::Json&)> in_json;
};

std::vector<EnumKey> enum_keys() {
  return {
      {"integrator.method", enum_texts<IntegratorMethod>(),
       [](const Scenario& s) { return to_string(s.integrator.method); },
       [](const json::Json& j) { return j["integrator"]["method"].get<std::string>(); }},
      {"output.specific_force", enum_texts<SpecificForceMode>(),
       [](const Scenario& s) { return to_string(s.output.specific_force); },
       [](const json::Json& j) { return j["output"]["specific_force"].get<std::string>(); }},
      {"output.accelerations", enum_texts<AccelerationSource>(),
       [](const Scenario& s) { return to_string(s.output.accelerations); },
       [](const json::Json& j) {  // written only when not the default
         return j["output"].contains("accelerations") ? j["output"]["accelerations"].get<std::string>()
                                                      : std::string("evaluated");
       }},
      {"station.mode", enum_texts<StationMode>(), [](const Scenario& s) { return to_string(s.station.mode); },
       [](const json::Json& j) { return j["station"]["mode"].get<std::string>(); }},
      {"umbilicals[].preload", enum_texts<PreloadMode>(),
       [](const Scenario& s) { return to_string(s.umbilicals.at(0).preload); },
       [](const json::Json& j) { return j["umbilicals"][0]["preload"].get<std::string>(); }},
      {"disturbers[].model", enum_texts<DisturberModel>(),
       [](const Scenario& s) { return to_string(s.disturbers.at(0).model); },
       [](const json::Json& j) { return j["disturbers"][0]["model"].get<std::string>(); }},
      {"disturbances.station.sines[].kind", enum_texts<MotionKind>(),
       [](const Scenario& s) { return to_string(s.station_motion.sines.at(0).kind); },
       [](const json::Json& j) { return j["disturbances"]["station"]["sines"][0]["kind"].get<std::string>(); }},
      {"disturbances.station.random[].kind", enum_texts<MotionKind>(),
       [](const Scenario& s) { return to_string(s.station_motion.random.at(0).kind); },
       [](const json::Json& j) { return j["disturbances"]["station"]["random"][0]["kind"].get<std::string>(); }},
      {"disturbances.forces[].shape", enum_texts<ForceShape>(),
       [](const Scenario& s) { return to_string(s.forces.at(0).shape); },
       [](const json::Json& j) { return j["disturbances"]["forces"][0]["shape"].get<std::string>(); }},
      {"aris.controller.pk.mass", enum_texts<aris::PkMass>(),
       [](const Scenario& s) { return to_string(s.aris.at(0).controller.pk_mass); },
       [](const json::Json& j) { return j["aris"]["controller"]["pk"]["mass"].get<std::string>(); }},
      {"aris.sensors.accelerometers.location", enum_texts<AccelerometerLocation>(),
       [](const Scenario& s) { return to_string(s.aris.at(0).accelerometers.location); },
       [](const json::Json& j) { return j["aris"]["sensors"]["accelerometers"]["location"].get<std::string>(); }},
  };
}

std::string joined(const std::vector<std::string>& v) {
  std::string o;
  for (const auto& x : v) o += (o.empty() ? "" : ", ") + x;
  return o;
}

}  // namespace

TEST(ScenarioEnums, EveryTableHoldsEveryValueOnceAndRoundTrips) {
  check_table<IntegratorMethod>(10, "IntegratorMethod");
  check_table<SpecificForceMode>(2, "SpecificForceMode");
  check_table<AccelerationSource>(2, "AccelerationSource");
  check_table<StationMode>(3, "StationMode");
  check_table<StationCoupling>(2, "StationCoupling");
  check_table<StationInterface>(2, "StationInterface");
  check_table<PreloadMode>(4, "PreloadMode");
  check_table<DisturberModel>(2, "DisturberModel");
  check_table<MotionKind>(2, "MotionKind");
  check_table<ForceShape>(4, "ForceShape");
  check_table<AccelerometerLocation>(2, "AccelerometerLocation");
  check_table<aris::PkMass>(2, "PkMass");
}

// The schema key is where the reference and the loader find the values: it
// lists exactly the enum's table (and racks[].aris the same as aris).
TEST(ScenarioEnums, SchemaKeysTakeTheirChoicesFromTheEnumTables) {
  for (const EnumKey& k : enum_keys()) {
    const schema::Key* key = schema::find(k.pattern);
    ASSERT_NE(key, nullptr) << k.pattern;
    EXPECT_EQ(key->type, schema::Type::Enum) << k.pattern;
    EXPECT_EQ(key->choices, k.texts) << k.pattern;
    const std::string own = std::string(k.pattern).rfind("aris.", 0) == 0 ? "racks[]." + std::string(k.pattern) : "";
    if (!own.empty()) {
      ASSERT_NE(schema::find(own), nullptr) << own;
      EXPECT_EQ(schema::find(own)->choices, k.texts) << own;
    }
  }
  // every Enum key of a scenario that reaches the Scenario is one of the above
  std::set<std::string> covered;
  for (const EnumKey& k : enum_keys()) covered.insert(k.pattern);
  for (const schema::Key& k : schema::keys()) {
    if (k.type != schema::Type::Enum || k.path == "bare_numbers" || k.path.rfind("racks[].aris.", 0) == 0) continue;
    // a flexible station's input-only switches (no resolved JSON): tests/model/test_flexible_station.cpp loads them
    if (k.path == "station.coupling" || k.path == "station.interface") continue;
    EXPECT_EQ(covered.count(k.path), 1u) << k.path << ": an enumerated key this test does not cover";
  }
}

// text in the file -> enum in the Scenario -> text in the resolved JSON, for
// every value of every enumerated key.
TEST(ScenarioEnums, EveryValueLoadsAndPrintsBackUnchanged) {
  for (const EnumKey& k : enum_keys()) {
    for (const std::string& v : k.texts) {
      const Text t = scenario_text([&](const std::string& p) { return p == k.pattern ? v : std::string(); });
      Scenario s;
      try {
        s = load_scenario_text(t.yaml, "enums.yaml");
      } catch (const InputError& e) {
        ADD_FAILURE() << k.pattern << " = " << v << ": " << e.what() << "\n" << t.yaml;
        continue;
      }
      EXPECT_EQ(k.loaded(s), v) << k.pattern;
      EXPECT_EQ(k.in_json(scenario_json(s)), v) << k.pattern;
    }
  }
}

// A value outside the table: FILE:LINE: KEY: 'VALUE' is not one of: the table's texts.
TEST(ScenarioEnums, ABadValueNamesFileLineKeyAndTheAllowedValues) {
  for (const EnumKey& k : enum_keys()) {
    const Text t = scenario_text([&](const std::string& p) { return p == k.pattern ? "bogus" : std::string(); });
    const InputError e = test::load_error(t.yaml, {}, "enums.yaml");
    const std::string path = [&] {  // the pattern with the list indices of this file ([0])
      std::string o;
      for (const char c : std::string(k.pattern)) o += c == '[' ? std::string("[0") : std::string(1, c);
      return o;
    }();
    EXPECT_EQ(e.file, "enums.yaml") << k.pattern;
    EXPECT_EQ(e.line, t.line.at(k.pattern)) << k.pattern;
    EXPECT_EQ(e.key, path) << k.pattern;
    EXPECT_EQ(e.reason, "'bogus' is not one of: " + joined(k.texts)) << k.pattern;
    EXPECT_EQ(std::string(e.what()), "enums.yaml:" + std::to_string(t.line.at(k.pattern)) + ": " + path +
                                         ": 'bogus' is not one of: " + joined(k.texts));
  }
}
