// Commented starting scenarios (`arisim template passive|aris|disturber`):
// the thesis's baseline rack on its umbilicals, with every dimensional value
// carrying its unit, each key explained in a comment.  Each loads as is.
#pragma once

#include <string>
#include <vector>

namespace arisim {

// "passive", "aris", "disturber".
const std::vector<std::string>& scenario_template_names();

// The template's YAML text; std::invalid_argument for an unknown name.
std::string scenario_template(const std::string& name);

}  // namespace arisim
