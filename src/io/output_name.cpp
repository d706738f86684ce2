#include "arisim/io/output_name.hpp"

namespace arisim {

std::string safe_file_name(const std::string& name) {
  std::string s;
  s.reserve(name.size());
  for (char c : name) {
    const unsigned char u = static_cast<unsigned char>(c);
    s += (c == '/' || c == '\\' || u < 0x20 || u == 0x7f) ? '_' : c;
  }
  if (s.empty() || s == "." || s == ".." || s[0] == '-') s = "arisim_" + s;
  return s;
}

}  // namespace arisim
