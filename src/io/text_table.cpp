#include "io/text_table.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>

#include "io/number_text.hpp"

namespace steadyturn::io {
namespace {

// Enough to tell apart the steer angles of seed 001 Figures 16-18 (0.1°)
// and the residuals of a fit, without the noise of full precision.
constexpr int kReadableDigits = 6;
constexpr std::string_view kEmptyCell = "-";
constexpr int kColumnGap = 2;

}  // namespace

std::string readable_number(double value) {
    return std::isfinite(value) ? format_significant(value, kReadableDigits) : std::string{};
}

std::string readable_cell(const std::string& full) {
    const std::optional<double> x = parse_number(full);
    return x ? readable_number(*x) : full;
}

void write_text_table(std::ostream& out, const TextTable& table) {
    std::vector<std::size_t> width(table.header.size(), 0);
    auto shown = [](const std::string& cell) { return cell.empty() ? std::string(kEmptyCell) : cell; };
    auto measure = [&](const std::vector<std::string>& row) {
        for (std::size_t k = 0; k < row.size() && k < width.size(); ++k) width[k] = std::max(width[k], shown(row[k]).size());
    };
    measure(table.header);
    for (const auto& row : table.rows) measure(row);
    auto line = [&](const std::vector<std::string>& row) {
        for (std::size_t k = 0; k < row.size() && k < width.size(); ++k) {
            const bool last = k + 1 == row.size();
            out << std::left << std::setw(last ? 0 : static_cast<int>(width[k] + kColumnGap)) << shown(row[k]);
        }
        out << '\n';
    };
    line(table.header);
    for (const auto& row : table.rows) line(row);
}

}  // namespace steadyturn::io
