#pragma once
// Runs a program (the steadyturn binary, the plot script) through the shell
// and collects its exit status, standard output and standard error.

#include <sys/wait.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn::test {

struct CommandResult {
    int exit_code = -1;
    std::string out;
    std::string err;
};

inline std::string shell_quote(const std::string& arg) {
    std::string quoted = "'";
    for (const char ch : arg) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return quoted + "'";
}

inline CommandResult run_command(const std::vector<std::string>& argv) {
    const TempDir capture;
    std::string command;
    for (const std::string& arg : argv) command += shell_quote(arg) + " ";
    command += "</dev/null >" + shell_quote(capture.file("out")) + " 2>" + shell_quote(capture.file("err"));
    const int status = std::system(command.c_str());
    CommandResult result;
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    result.out = read_text(capture.file("out"));
    result.err = read_text(capture.file("err"));
    return result;
}

}  // namespace steadyturn::test
