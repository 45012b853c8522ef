#pragma once
// A handling map: the steady turns of a roll × steer grid (seed 001 Figures
// 12, 15–18), each point solved by solve_point and continued from a solved
// neighbour.
//
// Continuation, and why the result does not depend on the threads: the grid
// is cut into one task per roll value; a task sweeps its steer values in
// order, starting the first from the rigid-tyre guess and each next point
// from the predictor of its row's already solved points (below), and
// Newton with the Jacobian the point before ended with. A warm start that
// fails is retried from the neighbour's solution as it is, then from the
// rigid guess; then a backward sweep retries the points still unsolved next
// to a solved one from that side, before they are declared unsolved. An
// unsolved point is never used as a start, so it cannot poison its
// neighbours. Every point's chain of starts lies inside its own row, so any
// number of threads gives the very same numbers.

#include <cstddef>
#include <functional>
#include <vector>

#include "solver/point_result.hpp"
#include "solver/point_solver.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::solver {

struct MapGrid {
    std::vector<double> roll_rad;   // one task (row) per value
    std::vector<double> steer_rad;  // swept in this order within a row

    std::size_t size() const { return roll_rad.size() * steer_rad.size(); }
    // Position of (roll_rad[i], steer_rad[j]) in the results: roll-major.
    std::size_t index(std::size_t i, std::size_t j) const { return i * steer_rad.size() + j; }
};

struct MapOptions {
    PointOptions point;
    // Worker threads; 0 means one per core (std::thread::hardware_concurrency).
    unsigned threads = 0;
    // Predictor of a warm start: the polynomial through up to this many
    // solved points just before it in the row (1: the last solution as it
    // is). Through n points it lands within O(hⁿ) of the root: on the
    // default map 1, 3 and 6 points need about 6, 5 and 3 residual
    // evaluations per point. Six amplify the points' own round-off (1e-12
    // relative after polishing) by at most 63, the sum of |Lagrange
    // weights|, which Newton removes. A warm start that fails is retried
    // from the last solution as it is.
    int extrapolation_points = 6;
    // Newton only: start each warm-started point with chord steps on the
    // (inverse) Jacobian the previous point of the row ended with
    // (solve_point's `inverse_jacobian`), linearising only when they stop
    // contracting. One steer step changes the Jacobian by O(h), so the chord
    // steps contract by about that much, and most points need no
    // linearisation at all.
    bool reuse_jacobian = true;
    // Called after each finished row with (rows done, rows in all), one call
    // at a time, from whichever worker finished it. For progress reports.
    std::function<void(std::size_t, std::size_t)> on_row_done;
};

// Worker threads that `options.threads` asks for on this machine.
unsigned map_threads(const MapOptions& options);

// The points of `grid`, in the order of MapGrid::index. Thread-safe for a
// shared `vehicle`; throws only what the point solver throws.
std::vector<PointResult> solve_map(const vehicle::Vehicle& vehicle, const MapGrid& grid,
                                   const MapOptions& options = {});

}  // namespace steadyturn::solver
