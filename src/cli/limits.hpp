#pragma once
// The most work one command accepts (docs/limits.md). Each is checked before
// any work, with one line naming the options whose product is too large and
// the limit, so a typo (a step of 1e-9, one --set too many) fails at once
// instead of filling the memory or the disk.

#include <cstddef>
#include <string>
#include <vector>

namespace steadyturn::cli {

// `map` and each map of `sweep --map` are streamed row by row (docs/map.md
// "Streaming"): memory does not grow with the points, so the bound is the
// time (10⁸ points: hours of CPU) and the file (~70 GB at 15 digits).
inline constexpr std::size_t kMaxMapPoints = 100'000'000;
// A roll's row is solved and held whole (about 1.2 kB a point, its results
// and its text), a few rows per thread at once: 10⁵ points, ~120 MB a row.
inline constexpr std::size_t kMaxMapRowPoints = 100'000;

// `sweep`: variants × trim targets (about 1 ms of CPU each: minutes, not
// days). Also bounds the variants of `sweep --map`, whose maps cost more.
inline constexpr std::size_t kMaxSweepSolves = 100'000;

// `tyre`: rows of the table (load × camber × slip × kappa), ~100 B each, so
// 100 MB at most: far more than a chart of curves needs.
inline constexpr std::size_t kMaxTyreRows = 1'000'000;

// `--threads`: more workers than cores only adds switching; this bound
// keeps a typo (100000) from exhausting the process table.
inline constexpr unsigned kMaxThreads = 256;

// The product of `counts` (as a double: it may overflow size_t), for the
// checks above.
double product(const std::vector<std::size_t>& counts);

// Throws InputError "WHAT: 3 x 1000 x 1000 = 3000000 NOUN, more than the
// limit of 100000" when the product of `counts` exceeds `limit`.
void check_limit(const std::string& what, const std::vector<std::size_t>& counts, std::size_t limit,
                 const std::string& noun);

// Both limits of a map: rolls × columns ≤ kMaxMapPoints, columns ≤
// kMaxMapRowPoints. `column_option`: "--steer" or "--speed".
void check_map_limits(std::size_t rolls, std::size_t columns, const std::string& column_option);

}  // namespace steadyturn::cli
