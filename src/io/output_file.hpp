#pragma once
// Where a command's table goes: standard output, or a file written as a whole
// or not at all. The file is written to a temporary file in the same folder
// (so the final rename stays on one file system, hence atomic) and renamed
// over the target only once everything has been written and flushed; on any
// failure, including an exception from `write`, the temporary file is removed
// and the target is left as it was.

#include <functional>
#include <ostream>
#include <string>

namespace steadyturn::io {

// Calls write(stream) with std::cout when `path` is empty or "-", else with
// a stream on the temporary file. Throws std::runtime_error when the output
// cannot be written ("cannot write 'out.csv': No such file or directory").
void write_output(const std::string& path, const std::function<void(std::ostream&)>& write);

}  // namespace steadyturn::io
