#include "io/csv_rows.hpp"
#include "io/plain_text.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

#include "io/input_error.hpp"
#include "io/number_text.hpp"

namespace steadyturn::io {
namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

bool is_missing_word(std::string_view cell) {
    std::string t(cell);
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return t.empty() || t == "nan" || t == "-nan" || t == "+nan";
}

}  // namespace

CsvLines split_lines(std::string_view content) {
    if (content.substr(0, kUtf8Bom.size()) == kUtf8Bom) content.remove_prefix(kUtf8Bom.size());
    CsvLines out;
    std::size_t start = 0;
    while (start < content.size()) {
        const std::size_t end = std::min(content.find('\n', start), content.size());
        out.text.push_back(trim_blanks(content.substr(start, end - start)));
        start = end + 1;
    }
    return out;
}

char detect_separator(std::string_view line) {
    bool quoted = false;
    for (const char c : line) {
        if (c == '"') quoted = !quoted;
        if (c == ';' && !quoted) return ';';
    }
    return ',';
}

std::vector<std::string> split_row(std::string_view line, char separator, const std::string& file,
                                   std::size_t line_number) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    bool was_quoted = false;
    for (std::size_t k = 0; k < line.size(); ++k) {
        const char c = line[k];
        if (quoted) {
            if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
                cell += '"';
                ++k;
            } else if (c == '"') {
                quoted = false;
            } else {
                cell += c;
            }
        } else if (c == '"' && trim_blanks(cell).empty()) {
            quoted = true;
            was_quoted = true;
            cell.clear();
        } else if (c == separator) {
            cells.push_back(was_quoted ? cell : std::string(trim_blanks(cell)));
            cell.clear();
            was_quoted = false;
        } else {
            cell += c;
        }
    }
    if (quoted) throw InputError(file + ":" + std::to_string(line_number) + ": unterminated quoted cell");
    cells.push_back(was_quoted ? cell : std::string(trim_blanks(cell)));
    return cells;
}

bool blank_line(std::string_view line, char separator) {
    return std::all_of(line.begin(), line.end(),
                       [separator](char c) { return c == separator || c == ' ' || c == '\t' || c == '"'; });
}

std::optional<double> cell_number(std::string_view cell, char separator) {
    cell = trim_blanks(cell);
    if (is_missing_word(cell)) return std::numeric_limits<double>::quiet_NaN();
    std::string text(cell);
    if (separator == ';') std::replace(text.begin(), text.end(), ',', '.');
    const std::optional<double> x = parse_number(text);
    if (x && std::isnan(*x)) return x;                  // YAML's ".nan": missing as well
    if (!x || !std::isfinite(*x)) return std::nullopt;  // ".inf" is no measurement
    return x;
}

}  // namespace steadyturn::io
