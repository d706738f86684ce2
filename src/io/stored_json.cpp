#include "arisim/io/stored_json.hpp"

#include <nlohmann/json.hpp>

#include <functional>

#include "arisim/error.hpp"
#include "arisim/io/recorder.hpp"

namespace arisim {
namespace {

using Json = nlohmann::ordered_json;
constexpr const char* kRef = "hdf5_dataset";

// rows x columns of a numeric array (a list of numbers: columns 1), or rows -1
std::pair<long, long> numeric_shape(const Json& j) {
  if (!j.is_array() || j.empty()) return {-1, 0};
  if (j.front().is_number()) {
    for (const auto& x : j)
      if (!x.is_number()) return {-1, 0};
    return {static_cast<long>(j.size()), 1};
  }
  if (!j.front().is_array() || j.front().empty()) return {-1, 0};
  const size_t cols = j.front().size();
  for (const auto& row : j) {
    if (!row.is_array() || row.size() != cols) return {-1, 0};
    for (const auto& x : row)
      if (!x.is_number()) return {-1, 0};
  }
  return {static_cast<long>(j.size()), static_cast<long>(cols)};
}

std::string dataset_name(const std::string& pointer) {
  std::string n = pointer.substr(1);
  for (char& c : n)
    if (c == '/') c = '.';
  return "/inputs/" + n;
}

void split(Json& j, const std::string& pointer, std::vector<StoredArray>& out) {
  const auto [rows, cols] = numeric_shape(j);
  if (rows > 0 && static_cast<size_t>(rows * cols) > kInlineNumbers) {
    StoredArray a{dataset_name(pointer), pointer, Eigen::MatrixXd(rows, cols)};
    for (long r = 0; r < rows; ++r)
      for (long c = 0; c < cols; ++c)
        a.values(r, c) = (cols == 1 && j[static_cast<size_t>(r)].is_number()) ? j[static_cast<size_t>(r)].get<double>()
                                                                              : j[static_cast<size_t>(r)][static_cast<size_t>(c)].get<double>();
    j = Json{{kRef, a.dataset}, {"shape", {rows, cols}}};
    out.push_back(std::move(a));
    return;
  }
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it) {
      // RFC 6901 escapes, so that the pointer names one place
      std::string k = it.key(), e;
      for (char c : k) e += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
      split(it.value(), pointer + "/" + e, out);
    }
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) split(j[i], pointer + "/" + std::to_string(i), out);
  }
}

void join(Json& j, const std::function<Eigen::MatrixXd(const std::string&, long, long)>& read) {
  if (j.is_object() && j.size() == 2 && j.contains(kRef) && j.contains("shape") && j[kRef].is_string() &&
      numeric_shape(j["shape"]).first == 2) {
    const long rows = j["shape"][0].get<long>(), cols = j["shape"][1].get<long>();
    const Eigen::MatrixXd m = read(j[kRef].get<std::string>(), rows, cols);
    Json a = Json::array();
    for (long r = 0; r < rows; ++r) {
      if (cols == 1) {
        a.push_back(m(r, 0));
      } else {
        Json row = Json::array();
        for (long c = 0; c < cols; ++c) row.push_back(m(r, c));
        a.push_back(std::move(row));
      }
    }
    j = std::move(a);
    return;
  }
  if (j.is_object() || j.is_array())
    for (auto& v : j) join(v, read);
}

}  // namespace

std::string stored_array_description(const StoredArray& a) {
  return "the numbers at " + a.pointer + " of the scenario_json attribute (an input too large to spell out there)";
}

StoredJson split_stored_json(const std::string& json_text) {
  StoredJson s;
  Json j = Json::parse(json_text, nullptr, false);
  if (j.is_discarded()) {
    s.text = json_text;
    return s;
  }
  split(j, "", s.arrays);
  s.text = s.arrays.empty() ? json_text : j.dump(2) + "\n";
  return s;
}

void h5_write_stored_json(const std::string& file, const std::string& name, const std::string& json_text) {
  const StoredJson s = split_stored_json(json_text);
  for (const auto& a : s.arrays)
    h5_write_matrix(file, a.dataset, a.values, "SI", "", stored_array_description(a));
  h5_write_string_attribute(file, "/", name, s.text);
}

std::string read_stored_json(const std::string& file, const std::string& name) {
  const std::string text = h5_read_string_attribute(file, "/", name);
  if (text.find(kRef) == std::string::npos) return text;
  Json j = Json::parse(text, nullptr, false);
  if (j.is_discarded()) return text;
  join(j, [&](const std::string& path, long rows, long cols) {
    Eigen::MatrixXd m = h5_read_matrix(file, path);
    if (m.rows() != rows || m.cols() != cols)
      throw InputError(file, 0, path, "holds " + std::to_string(m.rows()) + " x " + std::to_string(m.cols()) +
                                          " numbers; the " + name + " attribute says " + std::to_string(rows) + " x " +
                                          std::to_string(cols));
    return m;
  });
  return j.dump(2) + "\n";
}

}  // namespace arisim
