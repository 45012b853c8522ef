#pragma once
// CSV text as the CLI tests read it back: split a line at a separator, and
// the rows of a table (after any '#' comment lines) as name → cell maps.

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace steadyturn::test {

inline std::vector<std::string> split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::stringstream s(line);
    for (std::string item; std::getline(s, item, sep);) out.push_back(item);
    if (!line.empty() && line.back() == sep) out.emplace_back();
    return out;
}

inline std::vector<std::map<std::string, std::string>> csv_rows(const std::string& text) {
    std::istringstream in(text);
    std::string header;
    while (std::getline(in, header) && header.rfind('#', 0) == 0) {
    }
    const auto names = split(header, ',');
    std::vector<std::map<std::string, std::string>> rows;
    for (std::string line; std::getline(in, line);) {
        const auto cells = split(line, ',');
        std::map<std::string, std::string> row;
        for (std::size_t k = 0; k < names.size() && k < cells.size(); ++k) row[names[k]] = cells[k];
        rows.push_back(row);
    }
    return rows;
}

}  // namespace steadyturn::test
