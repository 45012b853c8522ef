#include "io/output_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <stdexcept>

namespace steadyturn::io {

namespace {

// Attempts at a fresh temporary name before giving up (names are random, so
// a clash needs another writer in the same folder at the same moment).
constexpr int kTemporaryNameAttempts = 100;
// Permissions of a new output file before the umask, as for any created file.
constexpr mode_t kNewFileMode = 0666;

std::runtime_error write_error(const std::string& path, const std::string& reason) {
    return std::runtime_error("cannot write '" + path + "': " + reason);
}

// Creates (O_EXCL) an empty temporary file next to `target`; returns its name.
std::string create_temporary_beside(const std::filesystem::path& target) {
    std::random_device seed;
    std::mt19937_64 random(seed());
    for (int attempt = 0; attempt < kTemporaryNameAttempts; ++attempt) {
        std::filesystem::path name = target;
        name += ".tmp" + std::to_string(random());
        const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL, kNewFileMode);
        if (fd >= 0) {
            ::close(fd);
            return name.string();
        }
        if (errno != EEXIST) throw write_error(target.string(), std::strerror(errno));
    }
    throw write_error(target.string(), "no free temporary file name");
}

}  // namespace

void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
    if (path.empty() || path == "-") {
        write(std::cout);
        std::cout.flush();
        if (!std::cout) throw write_error("standard output", "write failed");
        return;
    }
    const std::string temporary = create_temporary_beside(path);
    try {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        write(out);
        out.close();
        if (!out) throw write_error(path, "write failed");
        if (std::rename(temporary.c_str(), path.c_str()) != 0) throw write_error(path, std::strerror(errno));
    } catch (...) {
        std::remove(temporary.c_str());
        throw;
    }
}

}  // namespace steadyturn::io
