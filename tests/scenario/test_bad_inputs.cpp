// Loads every file in tests/bad_inputs/ and checks the InputError against the
// table in tests/bad_inputs/README.md (error file, line, key, reason).
#include <dirent.h>

#include <fstream>
#include <set>
#include <sstream>

#include "test_support.hpp"

using namespace arisim;
using arisim::test::contains;

namespace {

const std::string kDir = std::string(ARISIM_SOURCE_DIR) + "/tests/bad_inputs";

struct Row {
  std::string input, error_file, key, reason;
  int line = -1;
};

std::string unquote(std::string s) {
  const size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  s = a == std::string::npos ? "" : s.substr(a, b - a + 1);
  if (s.size() >= 2 && s.front() == '`' && s.back() == '`') s = s.substr(1, s.size() - 2);
  std::string out;  // undo markdown's \| escape
  for (size_t i = 0; i < s.size(); ++i)
    if (!(s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|')) out += s[i];
  return out;
}

// Split a markdown table row on unescaped '|'.
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (size_t i = 1; i < line.size(); ++i) {
    if (line[i] == '|' && line[i - 1] != '\\') {
      out.push_back(unquote(cur));
      cur.clear();
    } else {
      cur += line[i];
    }
  }
  return out;
}

std::vector<Row> read_table() {
  std::ifstream in(kDir + "/README.md");
  std::vector<Row> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const auto c = cells(line);
    if (c.size() < 5) continue;
    Row r{c[0], c[1], c[3] == "-" ? "" : c[3], c[4], std::stoi(c[2])};
    rows.push_back(r);
  }
  return rows;
}

std::set<std::string> yaml_files() {
  std::set<std::string> out;
  if (DIR* d = opendir(kDir.c_str())) {
    while (dirent* e = readdir(d)) {
      const std::string n = e->d_name;
      if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") out.insert(n);
    }
    closedir(d);
  }
  return out;
}

}  // namespace

TEST(BadInputs, EveryFileIsListedAndThereAreAtLeast40) {
  const auto rows = read_table();
  std::set<std::string> listed;
  for (const auto& r : rows) listed.insert(r.input);
  const auto files = yaml_files();
  EXPECT_GE(files.size(), 40u);
  for (const auto& f : files) EXPECT_TRUE(listed.count(f)) << f << " has no row in README.md";
  for (const auto& r : rows) EXPECT_TRUE(files.count(r.input)) << r.input << " is listed but missing";
}

TEST(BadInputs, EachThrowsTheDocumentedInputError) {
  const auto rows = read_table();
  ASSERT_GE(rows.size(), 40u);
  for (const auto& r : rows) {
    SCOPED_TRACE(r.input);
    const std::string path = kDir + "/" + r.input;
    try {
      load_scenario(path);
      ADD_FAILURE() << r.input << " loaded without error";
      continue;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file, kDir + "/" + r.error_file) << e.what();
      EXPECT_EQ(e.line, r.line) << e.what();
      EXPECT_EQ(e.key, r.key) << e.what();
      EXPECT_FALSE(e.reason.empty());
      EXPECT_TRUE(contains(e.reason, r.reason)) << e.what() << "\n  wanted reason containing: " << r.reason;
      // A value error always has a key; only document-level errors (syntax,
      // empty file, top-level shape) lack one.  A line whenever one exists.
      if (r.key.empty()) {
        EXPECT_TRUE(contains(e.reason, "YAML") || contains(e.reason, "empty") || contains(e.reason, "top level"))
            << e.what();
      } else {
        EXPECT_FALSE(e.key.empty()) << e.what();
      }
      if (r.line != 0) {
        EXPECT_GT(e.line, 0) << e.what();
      }
    } catch (const std::exception& e) {
      ADD_FAILURE() << r.input << ": not an InputError: " << e.what();
    }
  }
}
