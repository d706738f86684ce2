// YAML document parsing and --set overrides ("racks[0].mass=30 slug").
#include <cctype>

#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "arisim/error.hpp"
#include "arisim/scenario/schema.hpp"
#include "loader_parts.hpp"

namespace arisim::scen {
namespace {

struct Segment {
  std::string key;  // empty for an index
  long index = -1;
};

[[noreturn]] void bad_override(const std::string& spec, const std::string& path, const std::string& reason) {
  throw InputError("", 0, path.empty() ? "--set" : path, reason + " (in --set '" + spec + "')");
}

std::vector<Segment> split_path(const std::string& path, const std::string& spec) {
  std::vector<Segment> segs;
  size_t i = 0;
  while (i < path.size()) {
    size_t start = i;
    while (i < path.size() && (std::isalnum(static_cast<unsigned char>(path[i])) || path[i] == '_')) ++i;
    if (i == start) bad_override(spec, path, "bad key path '" + path + "'");
    segs.push_back({path.substr(start, i - start), -1});
    while (i < path.size() && path[i] == '[') {
      const size_t close = path.find(']', i);
      const std::string digits = close == std::string::npos ? "" : path.substr(i + 1, close - i - 1);
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
        bad_override(spec, path, "bad index in key path '" + path + "'");
      if (digits.size() > 9) bad_override(spec, path, "index " + digits + " in key path '" + path + "' is out of range");
      segs.push_back({"", std::stol(digits)});
      i = close + 1;
    }
    if (i < path.size()) {
      if (path[i] != '.' || i + 1 == path.size()) bad_override(spec, path, "bad key path '" + path + "'");
      ++i;
    }
  }
  if (segs.empty()) bad_override(spec, path, "empty key path");
  return segs;
}

std::string prefix_path(const std::vector<Segment>& segs, size_t n) {
  std::string p;
  for (size_t i = 0; i < n; ++i)
    p += segs[i].index >= 0 ? "[" + std::to_string(segs[i].index) + "]" : (p.empty() ? "" : ".") + segs[i].key;
  return p;
}

// Recursion (not Node assignment, which would alias nodes in yaml-cpp).
void set_at(YAML::Node node, const std::vector<Segment>& segs, size_t i, const YAML::Node& value,
            const std::string& spec) {
  const Segment& s = segs[i];
  const bool last = i + 1 == segs.size();
  const std::string here = prefix_path(segs, i + 1);
  if (s.index >= 0) {
    if (!node.IsSequence()) bad_override(spec, here, "'" + prefix_path(segs, i) + "' is not a list");
    if (static_cast<size_t>(s.index) >= node.size())
      bad_override(spec, here, "index " + std::to_string(s.index) + " out of range ('" + prefix_path(segs, i) +
                                   "' has " + std::to_string(node.size()) + " entries)");
    if (last) {
      node[static_cast<size_t>(s.index)] = value;
      return;
    }
    set_at(node[static_cast<size_t>(s.index)], segs, i + 1, value, spec);
    return;
  }
  if (!node.IsMap() && !node.IsNull())
    bad_override(spec, here, "'" + prefix_path(segs, i) + "' is not a mapping");
  if (last) {
    if (node.IsMap())
      if (const schema::Key* k = schema::find(schema::pattern_of(here)))
        for (const auto& other : k->excludes) node.remove(other);  // keys that exclude each other
    node[s.key] = value;
    return;
  }
  const YAML::Node existing = node.IsMap() ? static_cast<const YAML::Node&>(node)[s.key] : YAML::Node();
  if (!existing.IsDefined() || existing.IsNull()) node[s.key] = YAML::Node(YAML::NodeType::Map);
  set_at(node[s.key], segs, i + 1, value, spec);
}

YAML::Node parse_value(const std::string& text, const std::string& spec, const std::string& path) {
  if (text.find_first_not_of(" \t") == std::string::npos) return YAML::Node(std::string());
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    bad_override(spec, path, "value is not valid YAML: " + e.msg);
  }
}

// A YAML scalar's text, or `fallback` when absent or not a scalar.
std::string scalar_or(const YAML::Node& n, const std::string& fallback) {
  if (!n.IsDefined() || !n.IsScalar()) return fallback;
  return n.Scalar();
}

bool is_block(const YAML::Node& n) { return n.IsDefined() && n.IsMap(); }

// A rack's ARIS has two spellings, racks[i].aris.KEY and (with aris.rack) the
// top-level aris.KEY; a --set path in the one the document does not use is
// redirected to the one it does, so scripts need not know which is used:
//   aris.KEY on a document without a top-level aris: and exactly one
//     racks[i].aris -> racks[i].aris.KEY (several: refused, naming them);
//   racks[i].aris.KEY when the top-level aris: isolates that rack -> aris.KEY.
std::vector<Segment> redirect_aris(const YAML::Node& root, std::vector<Segment> segs, const std::string& spec) {
  const YAML::Node racks = root["racks"];
  if (!racks.IsDefined() || !racks.IsSequence()) return segs;
  const YAML::Node top = root["aris"];
  if (segs.size() > 1 && segs[0].key == "aris" && segs[1].index < 0 && !is_block(top)) {
    std::vector<size_t> with;
    for (size_t i = 0; i < racks.size(); ++i)
      if (racks[i].IsMap() && is_block(racks[i]["aris"])) with.push_back(i);
    if (with.size() > 1) {
      std::string list;
      for (size_t i : with) list += (list.empty() ? "" : ", ") + ("racks[" + std::to_string(i) + "].aris");
      bad_override(spec, prefix_path(segs, segs.size()),
                   "the scenario gives each rack its own ARIS (" + list + "): name the rack's one");
    }
    if (with.size() == 1) {
      std::vector<Segment> out = {{"racks", -1}, {"", static_cast<long>(with[0])}};
      out.insert(out.end(), segs.begin(), segs.end());
      return out;
    }
    return segs;
  }
  if (segs.size() > 3 && segs[0].key == "racks" && segs[1].index >= 0 && segs[2].key == "aris" &&
      is_block(top) && static_cast<size_t>(segs[1].index) < racks.size()) {
    const YAML::Node rack = racks[static_cast<size_t>(segs[1].index)];
    if (!rack.IsMap() || is_block(rack["aris"])) return segs;
    if (scalar_or(rack["name"], "rack") != scalar_or(top["rack"], "rack")) return segs;
    return std::vector<Segment>(segs.begin() + 2, segs.end());
  }
  return segs;
}

}  // namespace

namespace {
// Counts the documents of a YAML stream (parse events are dropped), and where
// the second one starts (its first node, else its start).
struct DocumentCounter : YAML::EventHandler {
  int docs = 0;
  YAML::Mark second;
  bool second_node = false;
  void node(const YAML::Mark& m) {
    if (docs == 2 && !second_node) second = m, second_node = true;
  }
  void OnDocumentStart(const YAML::Mark& m) override {
    if (docs++ == 1) second = m;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(m);
  }
  void OnMapEnd() override {}
};
}  // namespace

YAML::Node parse_document(const std::string& text, const Source& src) {
  // Not YAML::LoadAll: in yaml-cpp 0.7 it loops forever, allocating, on text it
  // cannot consume, e.g. a leading ',' (found by fuzz/fuzz_scenario; fixed
  // upstream in yaml-cpp 0.8, jbeder/yaml-cpp#1319).  Instead: the first
  // document with YAML::Load, and at most two parser passes to see whether a
  // second one follows.
  YAML::Node doc;
  DocumentCounter count;
  try {
    doc = YAML::Load(text);
    std::istringstream in(text);
    YAML::Parser parser(in);
    for (int i = 0; i < 2 && parser.HandleNextDocument(count); ++i) {
    }
  } catch (const YAML::Exception& e) {
    throw InputError(src.file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "invalid YAML: " + e.msg);
  }
  if (doc.IsNull() && count.docs > 1)  // the parser did not move: nothing it can read as a document
    throw InputError(src.file, count.second.line >= 0 ? count.second.line + 1 : 0, "",
                     "invalid YAML: no document can be read here (a stray ',' or flow indicator?)");
  if (count.docs == 0 || doc.IsNull())
    throw InputError(src.file, 0, "", "the scenario file is empty (no YAML document)");
  if (count.docs > 1) {
    const int line = count.second.line >= 0 ? count.second.line + 1 : 0;
    throw InputError(src.file, line, "", "more than one YAML document ('---'); a scenario is one document");
  }
  if (!doc.IsMap()) throw InputError(src.file, doc.Mark().line + 1, "", "the top level must be a mapping of keys");
  return doc;
}

void apply_overrides(YAML::Node root, const std::vector<std::string>& overrides, Source& src) {
  for (const auto& spec : overrides) {
    const size_t eq = spec.find('=');
    if (eq == std::string::npos) bad_override(spec, "", "expected KEY=VALUE");
    std::string path = spec.substr(0, eq);
    while (!path.empty() && std::isspace(static_cast<unsigned char>(path.back()))) path.pop_back();
    while (!path.empty() && std::isspace(static_cast<unsigned char>(path.front()))) path.erase(0, 1);
    const auto segs = redirect_aris(root, split_path(path, spec), spec);
    set_at(root, segs, 0, parse_value(spec.substr(eq + 1), spec, path), spec);
    src.overrides.emplace_back(prefix_path(segs, segs.size()), spec);
  }
}

}  // namespace arisim::scen
