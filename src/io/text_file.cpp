#include "io/text_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "io/input_error.hpp"

namespace steadyturn::io {

std::string read_text_file(const std::string& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file");
    if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory, not a file");
    std::ifstream in(path, std::ios::binary);
    if (!in.is_open()) throw InputError(path + ": cannot be opened for reading");
    std::ostringstream content;
    content << in.rdbuf();
    if (in.bad()) throw InputError(path + ": cannot be read");
    return content.str();
}

}  // namespace steadyturn::io
