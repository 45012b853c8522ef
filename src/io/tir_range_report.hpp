#pragma once
// Where a solved steady turn needs a .tir tyre outside the file's validity
// ranges (tyre/mf6_ranges.hpp), for the commands that solve: `point` and
// `trim` refuse such a point when the tyre's mode is `error`; `map` refuses
// likewise, and otherwise counts the points in a trailing `#` line
// (docs/tir.md, docs/map.md). Only solved points are judged: the iterates of
// a solve may wander anywhere.

#include <array>
#include <cstddef>
#include <span>
#include <string>

#include "io/vehicle_loader.hpp"
#include "solver/point_result.hpp"

namespace steadyturn::io {

// Solved points counted by the input outside its range, per wheel (indices
// of tyre::TirRangeInput: load, kappa, slip, camber).
struct TirRangeUse {
    bool has_tir = false;  // either tyre is a .tir
    std::size_t solved = 0;
    std::size_t outside = 0;  // solved points with any input of any .tir tyre outside
    std::array<std::size_t, 4> rear{}, front{};
};

TirRangeUse count_tir_range_use(const vehicle::Vehicle& v, std::span<const solver::PointResult> points);

// The counts of two parts of a map together (a streamed map counts row by row).
TirRangeUse& operator+=(TirRangeUse& total, const TirRangeUse& part);

// "# tir_ranges: 812 of 7171 solved points use a .tir tyre outside its
// validity ranges (rear: camber 800; front: camber 812, slip angle 3)"; empty
// when neither tyre is a .tir.
std::string tir_range_line(const TirRangeUse& use);

// Throws InputError naming the tyre file, the input and its range when a
// solved point has an input of a .tir tyre in `error` mode outside its range.
void check_tir_ranges(const LoadedVehicle& loaded, const solver::PointResult& p);

}  // namespace steadyturn::io
