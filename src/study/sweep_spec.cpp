// Sweep file reader (docs/studies.md): the scenario loader's typed, located
// YAML access (MapView: unknown keys rejected with a suggestion) on a second
// kind of file.
#include "arisim/study/sweep_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "../scenario/loader_parts.hpp"
#include "arisim/analysis/spectrum.hpp"
#include "arisim/analysis/term_study.hpp"
#include "arisim/error.hpp"
#include "arisim/scenario/loader.hpp"
#include "arisim/scenario/schema.hpp"

namespace arisim::study {
namespace {

namespace fs = std::filesystem;
using scen::Ctx;
using scen::MapView;

std::string read_text(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open " + what);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A YAML value as the right-hand side of an override: scalars as written,
// lists and mappings in flow style.
std::string value_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

// SI unit of a parameter: the resolved-scenario JSON's unit table (by the last
// key name), else the given value's unit in SI, "1" for true/false.
std::string param_unit(const YAML::Node& units_note, const std::string& key, const std::string& given) {
  const auto segs = split_key(key);
  const std::string last = segs.empty() ? key : segs.back();
  const bool disturber = !segs.empty() && segs[0] == "disturbers";
  for (auto it = units_note.begin(); it != units_note.end(); ++it) {
    const std::string names = it->first.Scalar();
    size_t p = 0;
    while (p < names.size()) {
      size_t q = names.find(',', p);
      if (q == std::string::npos) q = names.size();
      std::string tok = names.substr(p, q - p);
      while (!tok.empty() && tok.front() == ' ') tok.erase(0, 1);
      while (!tok.empty() && tok.back() == ' ') tok.pop_back();
      const size_t paren = tok.find(" (");
      const std::string name = tok.substr(0, paren);
      const std::string qual = paren == std::string::npos ? "" : tok.substr(paren + 2, tok.size() - paren - 3);
      if (name == last && (qual.empty() || (qual == "disturber" && disturber))) return it->second.Scalar();
      p = q + 1;
    }
  }
  YAML::Node n;
  try {
    n = YAML::Load(given);
  } catch (const YAML::Exception&) {
    return "";
  }
  const YAML::Node leaf = n.IsSequence() && n.size() > 0 ? n[0] : n;
  if (!leaf.IsScalar()) return "";
  if (leaf.Scalar() == "true" || leaf.Scalar() == "false") return "1";
  try {
    const units::Quantity q = units::parse_quantity(leaf.Scalar());
    return q.has_unit ? units::si_unit_name(q.dim) : "SI (a bare number, as given)";
  } catch (const std::exception&) {
    return "";
  }
}

// The dimension a parameter key wants, when it is one quantity (or a vector or
// list of them) of a single dimension other than 1; nullptr otherwise.
const units::Dimension* key_dimension(const std::string& key) {
  const schema::Key* k = schema::find(schema::pattern_of(key));
  if (!k || k->dims.empty()) return nullptr;
  if (k->type != schema::Type::Number && k->type != schema::Type::Vector3 && k->type != schema::Type::NumberList)
    return nullptr;
  if (k->dims.size() == 1 && k->dims[0].same(units::kDimensionless)) return nullptr;
  return &k->dims[0];
}

// A value for `key` as an override's right-hand side.  A dimensional bare
// number (not 0) is refused at `at`, or, with the sweep file's bare_numbers: si,
// given its SI unit (so that the scenario, which has not opted in, reads it).
std::string unit_checked_value(const Ctx& at, const std::string& key, const YAML::Node& n) {
  const units::Dimension* d = key_dimension(key);
  if (!d || !(n.IsScalar() || n.IsSequence())) return value_text(n);
  const schema::Key* k = schema::find(schema::pattern_of(key));
  const bool speed = schema::pattern_of(key) == "disturbers[].speed";
  auto fix = [&](const YAML::Node& leaf) -> YAML::Node {
    if (!leaf.IsScalar()) return leaf;
    units::Quantity q;
    try {
      q = units::parse_quantity(leaf.Scalar());
    } catch (const std::invalid_argument&) {
      return leaf;  // the scenario loader names what is wrong with it
    }
    if (q.has_unit || q.value == 0.0) return leaf;
    if (!at.source().bare_si)
      at.fail(key + " " + (speed ? units::missing_angular_speed_unit_reason(q.value) : units::missing_unit_reason(q.value, *d)) +
              " (or put 'bare_numbers: si' at the top of the sweep file to take bare numbers as SI)");
    if (k->dims.size() > 1)
      at.fail(key + ": give a unit (its dimension depends on another key, so a bare number cannot be read as SI)");
    return YAML::Node(leaf.Scalar() + " " + units::si_unit_name(*d));
  };
  if (n.IsScalar()) return value_text(fix(n));
  YAML::Node out(YAML::NodeType::Sequence);
  for (size_t i = 0; i < n.size(); ++i) out.push_back(fix(n[i]));
  return value_text(out);
}

// "key=value" with its value checked for a unit (unit_checked_value).
std::string unit_checked_override(const Ctx& at, const std::string& spec) {
  const size_t eq = spec.find('=');
  std::string key = spec.substr(0, eq);
  while (!key.empty() && key.back() == ' ') key.pop_back();
  while (!key.empty() && key.front() == ' ') key.erase(0, 1);
  YAML::Node v;
  try {
    v = YAML::Load(spec.substr(eq + 1));
  } catch (const YAML::Exception& e) {
    at.fail("value is not valid YAML: " + e.msg);
  }
  if (!v.IsDefined() || v.IsNull()) return spec;
  return key + "=" + unit_checked_value(at, key, v);
}

int width_of(const YAML::Node& n) { return n.IsSequence() ? static_cast<int>(n.size()) : 1; }

// "key=value" or a one-key mapping {key: value}.
std::string read_override(const Ctx& c) {
  if (c.node().IsScalar()) {
    const std::string s = c.node().Scalar();
    if (s.find('=') == std::string::npos) c.fail("expected 'key.path=value' or {key.path: value}, got '" + s + "'");
    return s;
  }
  if (!c.node().IsMap() || c.node().size() != 1)
    c.fail("expected 'key.path=value' or a mapping with one key {key.path: value}");
  const auto it = c.node().begin();
  return it->first.Scalar() + "=" + value_text(it->second);
}

// The key path of "key.path=value", trimmed.
std::string override_key(const std::string& spec) {
  std::string key = spec.substr(0, spec.find('='));
  while (!key.empty() && key.back() == ' ') key.pop_back();
  while (!key.empty() && key.front() == ' ') key.erase(0, 1);
  return key;
}

void add_param(SweepSpec& sp, const Ctx& at, const std::string& key, int width) {
  for (size_t k = 0; k < sp.param_keys.size(); ++k)
    if (sp.param_keys[k] == key) {
      if (sp.param_width[k] != width)
        at.fail("'" + key + "' has " + std::to_string(width) + " values here but " +
                std::to_string(sp.param_width[k]) + " in an earlier case");
      return;
    }
  sp.param_keys.push_back(key);
  sp.param_width.push_back(width);
}

std::string case_name(size_t i) {
  char b[32];
  std::snprintf(b, sizeof b, "case_%04zu", i);
  return b;
}

void read_grid(const Ctx& c, SweepSpec& sp) {
  if (!c.node().IsMap() || c.node().size() == 0) c.fail("expected a mapping {key.path: [values], ...}");
  std::vector<std::vector<YAML::Node>> axes;
  std::vector<Ctx> axis_at;  // each key's value, for messages
  for (auto it = c.node().begin(); it != c.node().end(); ++it) {
    const std::string key = it->first.Scalar();
    const Ctx v = c.child(it->second, key, Ctx(it->first, "", &c.source()).line());
    if (!v.node().IsSequence() || v.node().size() == 0) v.fail("expected a non-empty list of values");
    std::vector<YAML::Node> vals;
    for (size_t i = 0; i < v.node().size(); ++i) vals.push_back(v.node()[i]);
    for (const auto& n : vals)
      if (width_of(n) != width_of(vals[0])) v.fail("values of different lengths");
    for (const auto& k : sp.param_keys)
      if (k == key) v.fail("key given twice");
    add_param(sp, v, key, width_of(vals[0]));
    axes.push_back(vals);
    axis_at.push_back(v);
  }
  size_t n = 1;
  for (const auto& a : axes) n *= a.size();
  if (n > 10000000) c.fail("the grid has " + std::to_string(n) + " cases (more than 1e7)");
  for (size_t i = 0; i < n; ++i) {
    SweepCase sc;
    sc.name = case_name(i);
    size_t rest = i;
    std::vector<size_t> idx(axes.size());
    for (size_t k = axes.size(); k-- > 0;) {  // last key varies fastest
      idx[k] = rest % axes[k].size();
      rest /= axes[k].size();
    }
    for (size_t k = 0; k < axes.size(); ++k) {
      const std::string v = unit_checked_value(axis_at[k], sp.param_keys[k], axes[k][idx[k]]);
      sc.values.push_back(v);
      sc.overrides.push_back(sp.param_keys[k] + "=" + v);
    }
    sp.cases.push_back(std::move(sc));
  }
}

std::string number_text(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

void read_random(const Ctx& c, SweepSpec& sp) {
  MapView m(c, {"samples", "seed", "parameters"});
  const long samples = scen::read_int(m.require("samples"), 1, 10000000);
  const uint64_t seed = static_cast<uint64_t>(scen::read_int(m.require("seed", "an integer: the draws depend only on it"),
                                                             0, 9223372036854775807L));
  const Ctx pc = m.require("parameters");
  if (!pc.node().IsMap() || pc.node().size() == 0)
    pc.fail("expected a mapping {key.path: {distribution: ..., ...}}");
  std::vector<Distribution> dist;
  std::vector<std::string> units;
  for (auto it = pc.node().begin(); it != pc.node().end(); ++it) {
    const std::string key = it->first.Scalar();
    const Ctx pcx = pc.child(it->second, key, Ctx(it->first, "", &c.source()).line());
    MapView d(pcx, {"distribution", "min", "max", "mean", "std", "unit"});
    Distribution ds;
    ds.kind = scen::read_choice(d.require("distribution"), {"uniform", "normal", "log_uniform"});
    const bool normal = ds.kind == "normal";
    for (const char* k : normal ? std::vector<const char*>{"min", "max"} : std::vector<const char*>{"mean", "std"})
      if (d.has(k)) d.ctx().fail_key(k, std::string("'") + k + "' does not apply to distribution " + ds.kind);
    ds.a = scen::read_scalar(d.require(normal ? "mean" : "min"), units::kDimensionless);
    ds.b = scen::read_scalar(d.require(normal ? "std" : "max"), units::kDimensionless);
    if (normal && !(ds.b >= 0)) d.ctx().fail_key("std", "must not be negative");
    if (!normal && !(ds.b >= ds.a)) d.ctx().fail_key("max", "must be >= min");
    if (ds.kind == "log_uniform" && !(ds.a > 0)) d.ctx().fail_key("min", "must be positive for log_uniform");
    std::string unit;
    if (auto u = d.get("unit")) {
      unit = scen::read_string(*u);
      try {
        (void)units::parse_unit(unit);
      } catch (const std::invalid_argument& e) {
        u->fail(e.what());
      }
    }
    if (const units::Dimension* dim = key_dimension(key)) {
      if (unit.empty() && !c.source().bare_si)
        pcx.fail(units::missing_unit_reason(ds.a, *dim) + ": add 'unit:' to the parameter (or put 'bare_numbers: si' "
                 "at the top of the sweep file to take bare numbers as SI)");
      if (unit.empty()) unit = units::si_unit_name(*dim);
      else if (schema::pattern_of(key) != "disturbers[].speed") {
        try {
          (void)units::unit_factor(unit, *dim);
        } catch (const std::invalid_argument& e) {
          d.get("unit")->fail(e.what());
        }
      }
    }
    for (const auto& k : sp.param_keys)
      if (k == key) pcx.fail("key given twice");
    add_param(sp, pcx, key, 1);
    dist.push_back(ds);
    units.push_back(unit);
  }
  const auto draws = draw_samples(dist, samples, seed);
  for (long i = 0; i < samples; ++i) {
    SweepCase sc;
    sc.name = case_name(static_cast<size_t>(i));
    for (size_t k = 0; k < dist.size(); ++k) {
      const std::string v = number_text(draws[i][k]) + (units[k].empty() ? "" : " " + units[k]);
      sc.values.push_back(v);
      sc.overrides.push_back(sp.param_keys[k] + "=" + v);
    }
    sp.cases.push_back(std::move(sc));
  }
}

void read_cases(const Ctx& c, SweepSpec& sp) {
  const std::vector<Ctx> list = scen::read_seq(c);
  if (list.empty()) c.fail("expected a non-empty list of cases");
  std::vector<std::string> names;
  for (size_t i = 0; i < list.size(); ++i) {
    MapView m(list[i], {"name", "set"});
    SweepCase sc;
    sc.name = m.has("name") ? scen::read_name(*m.get("name")) : case_name(i);
    for (const auto& n : names)
      if (n == sc.name) m.ctx().fail_key("name", "duplicate case name '" + sc.name + "'");
    names.push_back(sc.name);
    if (auto s = m.get("set"))
      for (const Ctx& o : scen::read_seq(*s)) {
        const std::string spec = unit_checked_override(o, read_override(o));
        const std::string key = override_key(spec);
        const std::string value = spec.substr(spec.find('=') + 1);
        YAML::Node parsed;
        try {
          parsed = YAML::Load(value);
        } catch (const YAML::Exception& e) {
          o.fail("value is not valid YAML: " + e.msg);
        }
        add_param(sp, o, key, width_of(parsed));
        sc.overrides.push_back(spec);
      }
    sp.cases.push_back(std::move(sc));
  }
  // values per parameter key (the last override of a key wins, as in --set)
  for (auto& sc : sp.cases) {
    sc.values.assign(sp.param_keys.size(), "");
    for (const auto& o : sc.overrides) {
      const std::string key = override_key(o);
      for (size_t k = 0; k < sp.param_keys.size(); ++k)
        if (sp.param_keys[k] == key) sc.values[k] = o.substr(o.find('=') + 1);
    }
  }
}

std::string signal_dataset(const Ctx& at, const std::string& sig, const Scenario& base) {
  if (sig.rfind("points/", 0) == 0) {
    const std::string p = sig.substr(7);
    for (const auto& pt : base.points)
      if (pt.name == p) return "/points/" + p + "/specific_force";
    at.fail("no point named '" + p + "' in the base scenario");
  }
  if (sig == "station") return "/station/specific_force_cm";
  for (const auto& r : base.racks)
    if (r.name == sig) return "/" + sig + "/specific_force_cm";
  at.fail("'" + sig + "' is neither a rack, 'station' nor points/NAME of the base scenario");
}

void read_outputs(const std::optional<Ctx>& c, SweepSpec& sp, const Scenario& base, const Ctx& root) {
  SweepOutputs& o = sp.outputs;
  if (c) {
    MapView m(*c, {"signals", "requirement", "discard", "time_histories", "terms"});
    if (auto s = m.get("signals"))
      for (const Ctx& e : scen::read_seq(*s)) {
        o.signals.push_back(scen::read_string(e));
        o.datasets.push_back(signal_dataset(e, o.signals.back(), base));
      }
    if (auto r = m.get("requirement")) o.requirement = scen::read_choice(*r, analysis::requirement_names());
    if (auto d = m.get("discard")) {
      o.discard = scen::read_nonnegative(*d, units::kTime);
      if (o.discard >= base.duration)
        d->fail("must be shorter than the run (duration " + std::to_string(base.duration) + " s)");
    }
    if (auto t = m.get("time_histories")) o.time_histories = scen::read_bool(*t);
    if (auto t = m.get("terms"))
      for (const Ctx& e : scen::read_seq(*t)) o.terms.push_back(scen::read_choice(e, analysis::term_case_names()));
  }
  if (o.signals.empty()) {
    for (const auto& r : base.racks) o.signals.push_back(r.name);
    for (const auto& p : base.points)
      if (p.body != "station") o.signals.push_back("points/" + p.name);
    for (const auto& s : o.signals) o.datasets.push_back(signal_dataset(root, s, base));
  }
}

}  // namespace

std::vector<std::string> split_key(const std::string& key) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : key) {
    if (c == '.' || c == '[') {
      if (!cur.empty()) out.push_back(cur);
      cur = c == '[' ? "[" : "";
    } else if (c == ']') {
      out.push_back(cur + "]");
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

std::vector<std::string> SweepSpec::case_overrides(size_t i) const {
  std::vector<std::string> o = common;
  o.insert(o.end(), cases.at(i).overrides.begin(), cases.at(i).overrides.end());
  return o;
}

uint64_t fnv1a64(const std::string& s, uint64_t h) {
  for (unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::vector<std::vector<double>> draw_samples(const std::vector<Distribution>& params, long samples, uint64_t seed) {
  std::mt19937_64 gen(seed);
  auto u01 = [&]() { return static_cast<double>(gen() >> 11) * 0x1.0p-53; };
  std::vector<std::vector<double>> out(static_cast<size_t>(samples), std::vector<double>(params.size()));
  for (long i = 0; i < samples; ++i)
    for (size_t k = 0; k < params.size(); ++k) {
      const Distribution& d = params[k];
      const double u = u01();
      double v;
      if (d.kind == "uniform") {
        v = d.a + u * (d.b - d.a);
      } else if (d.kind == "log_uniform") {
        v = std::exp(std::log(d.a) + u * (std::log(d.b) - std::log(d.a)));
      } else {
        const double u2 = u01();
        v = d.a + d.b * std::sqrt(-2.0 * std::log(1.0 - u)) * std::cos(2.0 * M_PI * u2);
      }
      out[i][k] = v;
    }
  return out;
}

SweepSpec load_sweep(const std::string& path) {
  SweepSpec sp;
  sp.file = path;
  sp.text = read_text(path, "the sweep file");
  scen::Source src;
  src.file = path;
  src.dir = fs::path(path).parent_path().string();
  const YAML::Node doc = scen::parse_document(sp.text, src);
  const Ctx root(doc, "", &src);
  MapView m(root, {"base", "overrides", "duration", "study", "outputs", "bare_numbers"});
  src.bare_si = scen::read_bare_numbers(root);
  const Ctx bc = m.require("base", "the scenario file every case starts from, relative to the sweep file");
  const fs::path bp = fs::path(scen::read_string(bc));
  sp.base_path = (bp.is_absolute() || src.dir.empty() ? bp : fs::path(src.dir) / bp).lexically_normal().string();
  if (!fs::exists(sp.base_path)) bc.fail("no such scenario file '" + sp.base_path + "'");
  sp.base_text = read_text(sp.base_path, "the base scenario");
  if (auto o = m.get("overrides"))
    for (const Ctx& e : scen::read_seq(*o)) sp.common.push_back(unit_checked_override(e, read_override(e)));
  if (auto d = m.get("duration")) {
    (void)scen::read_positive(*d, units::kTime);
    sp.common.push_back("duration=" + unit_checked_value(*d, "duration", d->node()));
  }
  const Ctx st = m.require("study", "grid, random or cases");
  MapView sm(st, {"grid", "random", "cases"});
  int kinds = 0;
  for (const char* k : {"grid", "random", "cases"})
    if (sm.has(k)) {
      ++kinds;
      sp.kind = k;
    }
  if (kinds != 1) st.fail("give exactly one of grid, random or cases");
  if (sp.kind == "grid") read_grid(*sm.get("grid"), sp);
  else if (sp.kind == "random") read_random(*sm.get("random"), sp);
  else read_cases(*sm.get("cases"), sp);

  const Scenario base = load_scenario(sp.base_path, sp.common);
  const YAML::Node units_note = YAML::Load(scenario_to_json(base))["units"];
  for (size_t k = 0; k < sp.param_keys.size(); ++k) {
    std::string given;
    for (const auto& c : sp.cases)
      if (!c.values[k].empty()) {
        given = c.values[k];
        break;
      }
    sp.param_units.push_back(param_unit(units_note, sp.param_keys[k], given));
  }
  read_outputs(m.get("outputs"), sp, base, root);
  // case 0 must load: a bad key or value there is a broken study, not a failed case
  try {
    (void)load_scenario(sp.base_path, sp.case_overrides(0));
  } catch (const InputError& e) {
    throw InputError(path, 0, "study", "case 0 (" + sp.cases[0].name + ") does not load: " + e.what());
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx",
                static_cast<unsigned long long>(fnv1a64(sp.base_text, fnv1a64(std::string(1, '\0'), fnv1a64(sp.text)))));
  sp.hash = hex;
  return sp;
}

}  // namespace arisim::study
