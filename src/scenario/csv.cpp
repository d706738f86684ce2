// Measured station acceleration from a CSV file: a header line with column
// names, then one sample per line (',' separated; blank and '#' lines skipped).
// Errors name the CSV file and its line.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "arisim/error.hpp"
#include "loader_parts.hpp"

namespace arisim::scen {

std::string csv_trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\"");
  if (a == std::string::npos) return "";
  const size_t b = s.find_last_not_of(" \t\r\"");
  return s.substr(a, b - a + 1);
}

std::vector<std::string> csv_split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) out.push_back(csv_trim(f));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

namespace {


bool skippable(const std::string& line) {
  const std::string t = csv_trim(line);
  return t.empty() || t[0] == '#';
}

struct CsvReader {
  const std::string& file;
  const std::string& key;

  [[noreturn]] void fail(int line, const std::string& reason) const {
    throw InputError(file, line, key, "CSV file '" + file + "': " + reason);
  }

  size_t column(const std::vector<std::string>& header, const std::string& name) const {
    for (size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    std::string have;
    for (const auto& h : header) have += (have.empty() ? "" : ", ") + h;
    fail(1, "no column '" + name + "' in the header (columns: " + have + ")");
  }

  double number(const std::string& field, const std::string& col, int line) const {
    char* end = nullptr;
    const double v = std::strtod(field.c_str(), &end);
    if (field.empty() || *end != '\0') fail(line, "value '" + field + "' in column '" + col + "' is not a number");
    if (!std::isfinite(v)) fail(line, "value '" + field + "' in column '" + col + "' is not finite");
    return v;
  }
};

}  // namespace

void load_csv(CsvSeriesSpec& spec, const Ctx& at) {
  std::ifstream in(spec.file);
  if (!in) at.fail("cannot open CSV file '" + spec.file + "'");
  const CsvReader rd{spec.file, at.path()};
  std::string line;
  int n = 0;
  std::vector<std::string> header;
  while (header.empty() && std::getline(in, line)) {
    ++n;
    if (n == 1 && line.compare(0, 3, "\xEF\xBB\xBF") == 0) line.erase(0, 3);  // a UTF-8 byte order mark, as YAML allows
    if (!skippable(line)) header = csv_split(line);
  }
  if (header.empty()) rd.fail(0, "the file is empty (expected a header line and samples)");
  const int header_line = n;
  const size_t it = rd.column(header, spec.time_column);
  std::vector<size_t> ia;
  for (const auto& c : spec.columns) ia.push_back(rd.column(header, c));
  while (std::getline(in, line)) {
    ++n;
    if (skippable(line)) continue;
    const auto f = csv_split(line);
    if (f.size() != header.size())
      rd.fail(n, "line has " + std::to_string(f.size()) + " fields, the header (line " + std::to_string(header_line) +
                     ") has " + std::to_string(header.size()));
    const double t = rd.number(f[it], spec.time_column, n);
    if (!spec.t.empty() && !(t > spec.t.back()))
      rd.fail(n, "time " + f[it] + " is not greater than the previous sample's; time must increase strictly");
    Vec3 a;
    for (int k = 0; k < 3; ++k) a(k) = rd.number(f[ia[k]], spec.columns[k], n) * spec.scale;
    spec.t.push_back(t);
    spec.a.push_back(a);
  }
  if (spec.t.size() < 2) rd.fail(n, "needs at least two samples, found " + std::to_string(spec.t.size()));
}

}  // namespace arisim::scen
