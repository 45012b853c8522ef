#pragma once
// A content hash of an input file, recorded in the map CSV's header so that a
// map can be matched to the very parameter files that made it. FNV-1a 64
// (Fowler–Noll–Vo, the 64-bit offset basis and prime of the published
// algorithm): not cryptographic, only a fingerprint against edits.

#include <cstdint>
#include <string>
#include <string_view>

namespace steadyturn::io {

// FNV-1a 64 of `bytes`.
std::uint64_t fnv1a64(std::string_view bytes);

// FNV-1a 64 of the file's bytes, as 16 lower-case hex digits. Throws
// InputError when the file cannot be read.
std::string file_fnv1a64_hex(const std::string& path);

}  // namespace steadyturn::io
