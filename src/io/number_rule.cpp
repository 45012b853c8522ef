#include "io/number_rule.hpp"

#include <cmath>

#include "io/number_text.hpp"

namespace steadyturn::io {

std::string Rule::description() const {
    const bool has_lo = std::isfinite(lo_);
    const bool has_hi = std::isfinite(hi_);
    if (has_lo && has_hi) {
        return "a number in " + std::string(lo_open_ ? "(" : "[") + format_number(lo_) + ", " +
               format_number(hi_) + (hi_open_ ? ")" : "]");
    }
    if (has_lo) return std::string("a number ") + (lo_open_ ? "> " : ">= ") + format_number(lo_);
    if (has_hi) return std::string("a number ") + (hi_open_ ? "< " : "<= ") + format_number(hi_);
    return "a finite number";
}

std::string Rule::violation(std::string_view got) const {
    return "expected " + description() + ", got " + std::string(got);
}

}  // namespace steadyturn::io
