#pragma once
// Paths into the source tree, and whole-file and line helpers for tests that
// edit a shipped file into a bad one.

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace steadyturn::test {

// Appended, not `+`: GCC 12 at -O3 warns falsely (-Warray-bounds) on the
// temporaries of `std::string + const char*`.
inline std::string source_path(const std::string& relative) {
    std::string path(STEADYTURN_SOURCE_DIR);
    path.append("/").append(relative);
    return path;
}

inline std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// 1-based number of the line that starts with `line_start` (exactly one must).
inline int line_number_of(const std::string& text, const std::string& line_start) {
    int found = 0;
    int number = 1;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line); ++number) {
        if (line.rfind(line_start, 0) == 0) {
            if (found != 0) throw std::runtime_error("two lines start with '" + line_start + "'");
            found = number;
        }
    }
    if (found == 0) throw std::runtime_error("no line starts with '" + line_start + "'");
    return found;
}

// `text` with the line that starts with `line_start` replaced by `replacement`
// (which may hold several lines, or be empty to delete it).
inline std::string replace_line(const std::string& text, const std::string& line_start,
                                const std::string& replacement) {
    const int target = line_number_of(text, line_start);
    std::istringstream in(text);
    std::string out;
    int number = 1;
    for (std::string line; std::getline(in, line); ++number) {
        if (number != target) {
            out += line + "\n";
        } else if (!replacement.empty()) {
            out += replacement + "\n";
        }
    }
    return out;
}

}  // namespace steadyturn::test
