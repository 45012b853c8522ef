#pragma once
// A handling map: the steady turns of a roll × steer grid (seed 001 Figures
// 12, 15–18), or of a roll × speed grid (seed 004 Figures 20–24, logged
// track data): at every point the principal arc's first crossing of that
// steer or speed (MODEL.md §6 "Which root", solver/arc_point.hpp).
//
// Each roll value is one task: its principal arc is traced once, as far as
// the row needs, and every point of the row is solved exactly from it
// (Newton starts at a polynomial predictor through the row's last points
// when its root is the arc's, else at the arc's interpolant, with chord
// steps on the inverse Jacobian of the arc's two nodes around the point).
// A point is what
// `steadyturn point` gives at its (φ, δ), whatever the grid's step, because
// both solve the same arc's crossing; and every point's work lies inside its
// own row, so any number of threads gives the very same numbers.
//
// Streamed (stream_map): each row is solved and turned into its output bytes
// in the worker that took it, and the rows' bytes are handed on in grid order
// through a small reorder buffer (solver/ordered_rows.hpp), so memory is a
// few rows per thread, not the whole map (docs/map.md "Streaming").

#include <cstddef>
#include <functional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "solver/point_result.hpp"
#include "solver/point_solver.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

// The second axis of a map: steer (roll × steer, the handling map) or the
// speed of the rear contact (roll × speed).
enum class MapAxis { steer, speed };

struct MapGrid {
    std::vector<double> roll_rad;   // one task (row) per value
    std::vector<double> steer_rad;  // MapAxis::steer: the row's points, in this order
    std::vector<double> speed_mps;  // MapAxis::speed: the row's points, in this order
    MapAxis axis = MapAxis::steer;

    // A roll × steer grid (every member named: GCC's
    // -Wmissing-field-initializers flags aggregate initialisation that omits one).
    static MapGrid roll_by_steer(std::vector<double> rolls_rad, std::vector<double> steers_rad) {
        MapGrid grid;
        grid.roll_rad = std::move(rolls_rad);
        grid.steer_rad = std::move(steers_rad);
        return grid;
    }

    std::size_t columns() const { return axis == MapAxis::steer ? steer_rad.size() : speed_mps.size(); }
    std::size_t size() const { return roll_rad.size() * columns(); }
    // Position of (roll_rad[i], column j) in the results: roll-major.
    std::size_t index(std::size_t i, std::size_t j) const { return i * columns() + j; }
};

struct MapOptions {
    PointOptions point;
    // Worker threads; 0 means one per core (std::thread::hardware_concurrency).
    unsigned threads = 0;
    // Roll × steer maps: each point starts from the polynomial through up to
    // this many solved points just before it in the row (O(hⁿ) from the
    // root; six amplify their round-off by at most 63, the sum of |Lagrange
    // weights|, which Newton removes), kept only when its root is the arc's
    // crossing (ArcOptions::predictor_trust), else solved from the arc's
    // interpolant. 1: the arc's interpolant only, as `point`.
    int extrapolation_points = 6;
    // Roll × speed maps: the same in ln V over (x, δ), through up to this
    // many points. Their speed Newton starts ~1e-11 from the root, where its
    // chord steps still need two or three residuals; eight points instead of
    // six cut a 200 × 200 map's instructions by 14 % at 1.16 km/h steps and
    // 17 % at 2.5 km/h, cost 2.7 % at 5 km/h, and change no status; on roll
    // × steer rows seven or eight cost 2–4 % more than six (callgrind, whole
    // process, docs/map.md).
    int speed_extrapolation_points = 8;
    // Called after each row is handed on (in grid order) with (rows done,
    // rows in all), one call at a time, from whichever worker handed it on.
    // For progress reports.
    std::function<void(std::size_t, std::size_t)> on_row_done;
};

// Worker threads that `options.threads` asks for on this machine.
unsigned map_threads(const MapOptions& options);

// Row `row`'s points (roll_rad[row], in the order of the second axis) into
// `text`, the bytes that row contributes to the output (e.g. its CSV lines).
// Called in the worker that solved the row, concurrently for different rows.
using MapRowFormatter =
    std::function<void(std::size_t row, const std::vector<PointResult>& points, std::string& text)>;
// The rows' texts in grid order, one call at a time.
using MapRowWriter = std::function<void(std::size_t row, std::string_view text)>;

// Solves `grid` row by row on map_threads(options) threads (at most one per
// row), formats each row in its worker and writes the rows in order. Holds
// at most (kReorderRowsPerThread + 1) × threads rows at once. The first
// exception of the solver, `format` or `write` stops the map and is rethrown.
void stream_map(const vehicle::Vehicle& vehicle, const MapGrid& grid, const MapOptions& options,
                const MapRowFormatter& format, const MapRowWriter& write);

// The points of `grid`, in the order of MapGrid::index (stream_map into one
// vector: the whole map in memory). Thread-safe for a shared `vehicle`;
// throws only what the point solver throws.
std::vector<PointResult> solve_map(const vehicle::Vehicle& vehicle, const MapGrid& grid,
                                   const MapOptions& options = {});

}  // namespace steadyturn::solver
