// Quantity-valued command-line options (quantity_option.hpp).
#include "quantity_option.hpp"

#include <stdexcept>

#include "arisim/error.hpp"
#include "arisim/scenario/schema.hpp"

namespace arisim::cli {
namespace {

// Two spellings of the dimension for the help text.
std::string examples(const units::Dimension& d) {
  if (d.same(units::kTime)) return "'10 s' or '2 min'";
  if (d.same(units::kFrequency)) return "'20 Hz' or '1 mHz'";
  if (d.same(units::kLength)) return "'1 mm' or '0.5 ft'";
  if (d.same(units::kAcceleration)) return "'1 ug' or '1e-5 m/s^2'";
  return "'1 " + units::si_unit_name(d) + "'";
}

}  // namespace

std::string quantity_help(const units::Dimension& dim) {
  return "a quantity with a unit (e.g. " + examples(dim) + "); a bare number is in " + schema::unit_text(dim);
}

double quantity_option_value(const std::string& option, const std::string& text, const units::Dimension& dim) {
  try {
    return units::to_si(text, dim);
  } catch (const std::invalid_argument& e) {
    throw InputError("", 0, option, e.what());
  }
}

CLI::Option* add_quantity_option(CLI::App& app, const std::string& name, double& target,
                                 const units::Dimension& dim, const std::string& help) {
  const std::string long_name = name.substr(name.rfind(',') == std::string::npos ? 0 : name.rfind(',') + 1);
  CLI::Option* o = app.add_option_function<std::string>(
      name,
      [&target, dim, long_name](const std::string& text) {
        try {
          target = units::to_si(text, dim);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError(long_name, e.what());
        }
      },
      help + "; " + quantity_help(dim));
  o->type_name("QUANTITY");
  return o;
}

}  // namespace arisim::cli
