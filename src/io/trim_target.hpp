#pragma once
// Trim targets as the command line gives them: the options --speed, --radius,
// --roll of `trim`, and the compact SPEED@RADIUS form of `sweep --trim`
// ("40km/h@30m", "60km/h@34deg", "30m@22deg"): two quantities with units
// (io/quantity.hpp) of two different kinds among speed, length and angle.

#include <string>
#include <string_view>

#include "solver/trim.hpp"

namespace steadyturn::io {

// From the texts of --speed, --radius, --roll (empty: not given); exactly
// two must be given. Throws InputError naming the option at fault.
solver::TrimTarget trim_target_from_options(const std::string& speed, const std::string& radius,
                                            const std::string& roll, bool left);

// "A@B", the two in either order. Throws InputError naming `option`.
solver::TrimTarget parse_trim_target(std::string_view text, std::string_view option);

// The target in the A@B form, speed in km/h, roll in degrees ("40km/h@30m").
std::string target_label(const solver::TrimTarget& t);

}  // namespace steadyturn::io
