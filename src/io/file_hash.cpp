#include "io/file_hash.hpp"

#include <fstream>
#include <iterator>

#include "io/input_error.hpp"

namespace steadyturn::io {
namespace {

// The published FNV-1a 64 parameters (http://www.isthe.com/chongo/tech/comp/fnv/).
constexpr std::uint64_t kFnvOffsetBasis = 14695981039346656037ULL;
constexpr std::uint64_t kFnvPrime = 1099511628211ULL;
constexpr int kHexDigits = 16;  // 64 bits

}  // namespace

std::uint64_t fnv1a64(std::string_view bytes) {
    std::uint64_t hash = kFnvOffsetBasis;
    for (const char ch : bytes) {
        hash ^= static_cast<unsigned char>(ch);
        hash *= kFnvPrime;
    }
    return hash;
}

std::string file_fnv1a64_hex(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError("cannot read '" + path + "' to hash it");
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    std::uint64_t hash = fnv1a64(bytes);
    std::string hex(kHexDigits, '0');
    constexpr char kDigits[] = "0123456789abcdef";
    for (int k = kHexDigits - 1; k >= 0; --k, hash >>= 4) hex[k] = kDigits[hash & 0xF];
    return hex;
}

}  // namespace steadyturn::io
