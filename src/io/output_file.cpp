#include "io/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <random>
#include <stdexcept>

#include "io/input_error.hpp"
#include "io/quoted_text.hpp"
#include "io/temporary_file_guard.hpp"

namespace steadyturn::io {

namespace {

// Attempts at a fresh temporary name before giving up (names are random, so
// a clash needs another writer in the same folder at the same moment).
constexpr int kTemporaryNameAttempts = 100;
// Permissions of a new output file before the umask, as for any created file.
constexpr mode_t kNewFileMode = 0666;
constexpr mode_t kAnyWriteBit = S_IWUSR | S_IWGRP | S_IWOTH;
constexpr mode_t kPermissionBits = 07777;

bool is_standard_output(const std::string& path) { return path.empty() || path == "-"; }

std::runtime_error write_error(const std::string& path, const std::string& reason) {
    return std::runtime_error("cannot write " + in_quotes(path) + ": " + reason);
}

// What a file that is not a regular one is, for the message.
std::string kind_of(mode_t mode) {
    if (S_ISDIR(mode)) return "a directory";
    if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
    if (S_ISFIFO(mode)) return "a FIFO";
    if (S_ISSOCK(mode)) return "a socket";
    return "not a regular file";
}

// The status of an existing target (following symbolic links), or nullopt
// when there is none yet.
std::optional<struct stat> existing(const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) return std::nullopt;
    return st;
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

void check_output_path(const std::string& path) {
    if (is_standard_output(path)) return;
    const std::optional<struct stat> st = existing(path);
    if (!st) {
        const std::filesystem::path parent = std::filesystem::path(path).parent_path();
        const std::string folder = parent.empty() ? "." : parent.string();
        const std::optional<struct stat> dir = existing(folder);
        if (!dir) throw write_error(path, std::strerror(ENOENT));
        if (!S_ISDIR(dir->st_mode)) throw write_error(path, in_quotes(folder) + " is not a directory");
        if (::access(folder.c_str(), W_OK | X_OK) != 0) throw write_error(path, std::strerror(errno));
        return;
    }
    if (!S_ISREG(st->st_mode)) throw write_error(path, kind_of(st->st_mode) + ", not a regular file");
    if ((st->st_mode & kAnyWriteBit) == 0 || ::access(path.c_str(), W_OK) != 0) {
        throw write_error(path, "the file is read-only");
    }
}

void check_output_is_not_input(const std::string& output_option, const std::string& output,
                               std::span<const NamedPath> inputs) {
    if (is_standard_output(output)) return;
    const std::optional<struct stat> out = existing(output);
    if (!out) return;
    for (const NamedPath& in : inputs) {
        const std::optional<struct stat> st = existing(in.path);
        if (st && st->st_dev == out->st_dev && st->st_ino == out->st_ino) {
            throw InputError(output_option + " " + in_quotes(output) + ": is the input " + in.option + " " +
                             in_quotes(in.path) + "; write the output to another file");
        }
    }
}

void write_output(const std::string& path, const std::function<void(std::ostream&)>& write) {
    if (is_standard_output(path)) {
        write(std::cout);
        std::cout.flush();
        if (!std::cout) throw write_error("standard output", "write failed");
        return;
    }
    check_output_path(path);
    const std::optional<struct stat> previous = existing(path);
    const TemporaryFileGuard guard([&] { return create_temporary_beside(path); });
    const std::string& temporary = guard.path();
    try {
        // A replaced file keeps its permissions (the new one has the umask's).
        if (previous && ::chmod(temporary.c_str(), previous->st_mode & kPermissionBits) != 0) {
            throw write_error(path, std::strerror(errno));
        }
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
