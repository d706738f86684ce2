// Numbers in messages.
#pragma once
#include <string>

namespace arisim::units {

// The shortest decimal text of v that reads back to exactly v ("0.6", not
// "0.59999999999999998" or "0.600000").
std::string shortest_text(double v);

}  // namespace arisim::units
