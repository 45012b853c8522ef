#pragma once
// A whole input file as text, for readers that need its bytes (log files,
// parameter files edited in place). Every failure is one InputError line
// that names the file.

#include <string>

namespace steadyturn::io {

// Throws InputError: "logs/x.csv: no such file", "...: is a directory",
// "...: cannot be opened for reading", "...: cannot be read".
std::string read_text_file(const std::string& path);

}  // namespace steadyturn::io
