#pragma once
// Bad input: a parameter file or a command-line value that breaks a rule. The
// message is one line and says where (file, line, key path or option), what
// was expected and what was found; the CLI prints `steadyturn: error: <what>`
// and exits with status 2.

#include <stdexcept>

namespace steadyturn::io {

struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

}  // namespace steadyturn::io
