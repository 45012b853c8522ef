// The one-off check and timing of io::to_chars_significant against the
// reference it replaces, std::to_chars(general, digits) (docs/map.md
// "Benchmark"): byte-identical on `count` doubles of
// tests/support/double_samples.hpp (default 10⁸, each at 15 digits, the
// writers' default) plus the edge cases at every precision 1–17, and the CPU
// time per number of each (the same doubles, formatted again in a timed pass).
//
//   build/steadyturn_significant_digits_check [count] [seed]
//
// Exit status 1 on any difference (the first ten are printed).

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "io/number_text.hpp"
#include "io/significant_digits.hpp"
#include "support/double_samples.hpp"

namespace {

constexpr long kDefaultCount = 100'000'000;
constexpr std::uint64_t kDefaultSeed = 20261215;
constexpr int kShownMismatches = 10;
constexpr std::size_t kTimedSamples = 4'000'000;
constexpr int kBufferChars = 64;
constexpr int kFractionBits = 53;
constexpr int kDroppedBits = 64 - kFractionBits;
constexpr double kMapLowExponent = -6.0;
constexpr double kMapHighExponent = 4.0;

double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

long mismatches = 0;

void compare(double value, int digits) {
    char fast[kBufferChars], reference[kBufferChars];
    const char* fast_end = steadyturn::io::to_chars_significant(fast, value, digits);
    const char* reference_end =
        std::to_chars(reference, reference + kBufferChars, value, std::chars_format::general, digits).ptr;
    const auto length = fast_end - fast;
    if (length == reference_end - reference && std::memcmp(fast, reference, static_cast<std::size_t>(length)) == 0) {
        return;
    }
    if (++mismatches <= kShownMismatches) {
        std::printf("differs: %a at %d digits: %.*s, std::to_chars %.*s\n", value, digits, static_cast<int>(length),
                    fast, static_cast<int>(reference_end - reference), reference);
    }
}

// CPU nanoseconds per number of `format` over `values`.
template <class Format>
double time_per_number(const std::vector<double>& values, Format format) {
    char text[kBufferChars];
    std::size_t bytes = 0;
    const double start = cpu_seconds();
    for (const double v : values) bytes += static_cast<std::size_t>(format(text, v) - text);
    const double seconds = cpu_seconds() - start;
    if (bytes == 0) std::puts("");  // keeps the loop from being optimised away
    return 1e9 * seconds / static_cast<double>(values.size());
}

}  // namespace

int main(int argc, char** argv) {
    const long count = argc > 1 ? std::atol(argv[1]) : kDefaultCount;
    const std::uint64_t seed = argc > 2 ? std::strtoull(argv[2], nullptr, 10) : kDefaultSeed;
    constexpr int digits = steadyturn::io::kDefaultSignificantDigits;

    for (const double value : steadyturn::test::kFormatterEdgeCases) {
        for (int d = 1; d <= steadyturn::io::kMaxSignificantDigits; ++d) compare(value, d);
    }
    steadyturn::test::DoubleSamples samples(seed);
    const double start = cpu_seconds();
    for (long i = 0; i < count; ++i) compare(samples.next(), digits);
    std::printf("%ld doubles (seed %llu) at %d digits and %zu edge cases at 1-17: %ld differ from std::to_chars "
                "(%.0f s CPU)\n",
                count, static_cast<unsigned long long>(seed), digits, steadyturn::test::kFormatterEdgeCases.size(),
                mismatches, cpu_seconds() - start);

    // Timing: on the mix of the check (a fifth random bit patterns and a
    // fifth 16-digit ties, which take std::to_chars's path), and on the
    // magnitudes of a map's cells (log-uniform over 1e-6 … 1e4, either sign).
    steadyturn::test::DoubleSamples timed(seed + 1);
    std::vector<double> mix(kTimedSamples), map_like(kTimedSamples);
    for (double& v : mix) v = timed.next();
    std::mt19937_64 random(seed + 2);
    for (double& v : map_like) {
        const double unit = std::ldexp(static_cast<double>(random() >> kDroppedBits), -kFractionBits);
        v = (random() & 1 ? -1.0 : 1.0) * std::pow(10.0, kMapLowExponent + (kMapHighExponent - kMapLowExponent) * unit);
    }
    const auto fast = [](char* out, double v) { return steadyturn::io::to_chars_significant(out, v, digits); };
    const auto reference = [](char* out, double v) {
        return std::to_chars(out, out + kBufferChars, v, std::chars_format::general, digits).ptr;
    };
    for (const auto& [name, values] : {std::pair{"the check's mix", &mix}, std::pair{"map-like magnitudes", &map_like}}) {
        const double f = time_per_number(*values, fast), r = time_per_number(*values, reference);
        std::printf("CPU per number at %d digits, %s (%zu samples): to_chars_significant %.1f ns, std::to_chars %.1f ns "
                    "(%.2fx)\n",
                    digits, name, kTimedSamples, f, r, r / f);
    }
    return mismatches == 0 ? 0 : 1;
}
