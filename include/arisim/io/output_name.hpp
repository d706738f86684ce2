// A file name made from a free-form name (a scenario's `name`), safe to
// create in the current directory.
#pragma once

#include <string>

namespace arisim {

// `name` with every character that could leave the current directory or
// confuse a terminal replaced by '_': path separators ('/', '\\'), control
// characters (below 0x20, and DEL) and NUL.  A name that is then empty, "." or
// ".." (or starts with '-', which a later command line could read as an
// option) is prefixed with "arisim_".  "../../escaped" -> ".._.._escaped".
std::string safe_file_name(const std::string& name);

}  // namespace arisim
