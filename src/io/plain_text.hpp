#pragma once
// Small text helpers shared by the readers of YAML, .tir, CSV logs and the
// command line's grid options, so that all of them trim, compare and point
// at a line alike.

#include <string>
#include <string_view>

namespace steadyturn::io {

// `text` without leading and trailing white space (space, tab, CR, LF, VT, FF).
std::string_view trim_blanks(std::string_view text);

// `text` in ASCII lower case (keys, units and markers compare without case).
std::string lowercase(std::string_view text);

// "file:line: ", the start of an error line that points at an input line.
std::string file_line(const std::string& file, long long line);

}  // namespace steadyturn::io
