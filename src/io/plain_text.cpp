#include "io/plain_text.hpp"

#include <cctype>

namespace steadyturn::io {

std::string_view trim_blanks(std::string_view text) {
    const auto blank = [](char ch) { return std::isspace(static_cast<unsigned char>(ch)) != 0; };
    while (!text.empty() && blank(text.front())) text.remove_prefix(1);
    while (!text.empty() && blank(text.back())) text.remove_suffix(1);
    return text;
}

std::string lowercase(std::string_view text) {
    std::string out(text);
    for (char& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    return out;
}

std::string file_line(const std::string& file, long long line) { return file + ":" + std::to_string(line) + ": "; }

}  // namespace steadyturn::io
