#include "io/sweep_axis.hpp"

#include <string>

#include "io/grid_spec.hpp"
#include "io/input_error.hpp"

namespace steadyturn::io {

SweepAxis parse_sweep_axis(std::string_view text, std::string_view option) {
    const std::size_t eq = text.find('=');
    if (eq == std::string_view::npos) {
        throw InputError(std::string(option) + " '" + std::string(text) +
                         "': expected PARAMETER=VALUES, e.g. front.LKYC=0.9,1.0,1.1");
    }
    SweepAxis axis;
    axis.parameter = parse_parameter(text.substr(0, eq), option);
    axis.values = parse_grid_values(text.substr(eq + 1), std::string(option) + " " + axis.parameter.name);
    return axis;
}

std::vector<std::vector<Assignment>> full_factorial(const std::vector<SweepAxis>& axes) {
    std::vector<std::vector<Assignment>> out{{}};
    for (const SweepAxis& axis : axes) {
        std::vector<std::vector<Assignment>> next;
        next.reserve(out.size() * axis.values.size());
        for (const auto& partial : out) {
            for (const double value : axis.values) {
                next.push_back(partial);
                next.back().push_back({axis.parameter, value});
            }
        }
        out = std::move(next);
    }
    return out;
}

}  // namespace steadyturn::io
