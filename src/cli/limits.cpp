#include "cli/limits.hpp"

#include "io/input_error.hpp"
#include "io/number_text.hpp"

namespace steadyturn::cli {

double product(const std::vector<std::size_t>& counts) {
    double p = 1.0;
    for (const std::size_t n : counts) p *= static_cast<double>(n);
    return p;
}

void check_limit(const std::string& what, const std::vector<std::size_t>& counts, std::size_t limit,
                 const std::string& noun) {
    const double total = product(counts);
    if (total <= static_cast<double>(limit)) return;
    std::string factors;
    for (const std::size_t n : counts) factors += (factors.empty() ? "" : " x ") + std::to_string(n);
    throw io::InputError(what + ": " + (counts.size() > 1 ? factors + " = " : "") +
                         io::format_significant(total, 17) + " " + noun + ", more than the limit of " +
                         std::to_string(limit));
}

void check_map_limits(std::size_t rolls, std::size_t columns, const std::string& column_option) {
    check_limit("--roll x " + column_option, {rolls, columns}, kMaxMapPoints, "points");
    check_limit(column_option, {columns}, kMaxMapRowPoints, "values (the points of one roll, held together)");
}

}  // namespace steadyturn::cli
