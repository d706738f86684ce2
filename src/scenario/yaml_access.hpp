// Internal to the scenario module: typed, located access to a YAML tree.
//
// A Ctx is a YAML node plus its dotted key path and the source it came from,
// so every error can name FILE:LINE: KEY.  MapView checks a mapping's keys
// (unknown -> nearest-key suggestion, duplicates) once, up front.  The read_*
// functions convert values with units to SI and reject NaN/Inf/huge numbers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arisim/scenario/scenario.hpp"
#include "arisim/units/units.hpp"

namespace arisim::scen {

struct Source {
  std::string file;  // for messages
  std::string dir;   // folder for relative paths ("" = current directory)
  std::vector<std::pair<std::string, std::string>> overrides;  // (key path, original "k=v")
  // The file's top-level `bare_numbers: si`: a dimensional value given as a
  // bare number is taken as SI instead of refused (also for --set values).
  bool bare_si = false;
};

class Ctx {
 public:
  // key_line: line of the key that introduced this value (errors about a
  // block mapping or list point there rather than at its first entry).
  Ctx(YAML::Node node, std::string path, const Source* src, int key_line = 0)
      : node_(std::move(node)), path_(std::move(path)), src_(src), key_line_(key_line) {}

  const YAML::Node& node() const { return node_; }
  const std::string& path() const { return path_; }
  const Source& source() const { return *src_; }
  int line() const;  // 1-based, 0 when unknown (the key's line when known)

  std::string child_path(const std::string& key) const;
  Ctx child(const YAML::Node& n, const std::string& key, int key_line) const {
    return {n, child_path(key), src_, key_line};
  }
  Ctx element(const YAML::Node& n, size_t i) const;

  // Throw InputError at this node (or at path.key, with this node's line).
  [[noreturn]] void fail(const std::string& reason) const;
  [[noreturn]] void fail_key(const std::string& key, const std::string& reason) const;

 private:
  YAML::Node node_;
  std::string path_;
  const Source* src_;
  int key_line_ = 0;
};

// Throw InputError for `path` with `line` (handles values that came from --set).
[[noreturn]] void fail_at(const Source& src, const std::string& path, int line, const std::string& reason);

class MapView {
 public:
  // Requires a mapping whose keys are all in `allowed`, none repeated.
  MapView(const Ctx& ctx, std::vector<std::string> allowed);

  bool has(const std::string& key) const { return find(key) != nullptr; }
  std::optional<Ctx> get(const std::string& key) const;  // present and not null
  Ctx require(const std::string& key, const std::string& hint = "") const;
  const Ctx& ctx() const { return ctx_; }
  [[noreturn]] void fail_missing(const std::string& key, const std::string& hint = "") const;

 private:
  struct Entry {
    std::string key;
    YAML::Node key_node, value;
  };
  const Entry* find(const std::string& key) const;
  Ctx ctx_;
  std::vector<Entry> entries_;
};

// The top-level `bare_numbers` key of a file (only "si" is allowed): whether
// bare numbers are SI there.  `root` is the document's top-level mapping.
bool read_bare_numbers(const Ctx& root);

std::vector<Ctx> read_seq(const Ctx& c);  // a list (null -> empty)
std::string read_string(const Ctx& c);
std::string read_name(const Ctx& c);  // [A-Za-z0-9_-]+
bool read_bool(const Ctx& c);
long read_int(const Ctx& c, long min, long max);
std::string read_choice(const Ctx& c, const std::vector<std::string>& choices);

double read_scalar(const Ctx& c, const units::Dimension& d);
double read_positive(const Ctx& c, const units::Dimension& d);     // > 0
double read_nonnegative(const Ctx& c, const units::Dimension& d);  // >= 0
double read_angular_speed(const Ctx& c);  // rad/s, rpm, Hz (= rev/s)
std::vector<double> read_list(const Ctx& c, const units::Dimension& d);
Vec3 read_vec3(const Ctx& c, const units::Dimension& d);
Vec3 read_axis(const Ctx& c);  // non-zero, returned normalised
Mat3 read_mat3(const Ctx& c, const units::Dimension& d);
// 6x6 with per-block dimensions {top-left, top-right, bottom-left, bottom-right}.
Mat6 read_mat6(const Ctx& c, const std::array<units::Dimension, 4>& blocks);

// Physical checks (fail at c).
// check_inertia also makes an inertia that is symmetric within its tolerance
// exactly symmetric (the mean of it and its transpose).
void check_inertia(const Ctx& c, Mat3& inertia);
void check_sym_psd(const Ctx& c, const Mat6& m, const std::string& what);

}  // namespace arisim::scen
