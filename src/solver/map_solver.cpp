#include "solver/map_solver.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace steadyturn::solver {
namespace {

using equilibrium::State;

// The warm start of point j of a row from the solved points on one side of
// it (side +1: those before j, −1: those after; MapOptions::
// extrapolation_points): the polynomial through the run of up to that many
// solved points next to j, evaluated at steer j by Lagrange's formula.
// False when the neighbour on that side is not solved.
bool predict(const MapGrid& grid, std::size_t j, const PointResult* row, int side, int points, State& start) {
    const auto count = static_cast<std::ptrdiff_t>(grid.steer_rad.size());
    const auto target = static_cast<std::ptrdiff_t>(j);
    std::vector<std::ptrdiff_t> nodes;
    for (std::ptrdiff_t k = target - side; k >= 0 && k < count && static_cast<int>(nodes.size()) < points &&
                                           row[k].status == PointStatus::solved;
         k -= side) {
        nodes.push_back(k);
    }
    if (nodes.empty()) return false;
    const double* steer = grid.steer_rad.data();
    start.setZero();
    for (const std::ptrdiff_t k : nodes) {
        double weight = 1.0;
        for (const std::ptrdiff_t m : nodes) {
            if (m != k) weight *= (steer[j] - steer[m]) / (steer[k] - steer[m]);
        }
        start += weight * row[k].solution;
    }
    return true;
}

// `retry` replaces `p` when it is solved; the effort of both counts.
void keep_better(PointResult& p, PointResult retry) {
    retry.iterations += p.iterations;
    retry.residual_evaluations += p.residual_evaluations;
    if (retry.status == PointStatus::solved) {
        p = retry;
    } else {
        p.iterations = retry.iterations;
        p.residual_evaluations = retry.residual_evaluations;
    }
}

// Point j of row i continued from its solved neighbours on `side` (as in
// predict): from the polynomial predictor, and if that fails from the
// neighbour's own solution, which a high-order predictor can overshoot where
// the solution bends sharply (near the edges of the steady-turn region).
// Empty when the neighbour on that side is not solved.
std::optional<PointResult> solve_continued(const vehicle::Vehicle& v, const MapGrid& grid, std::size_t i,
                                           std::size_t j, const PointResult* row, int side, int points,
                                           const MapOptions& options, equilibrium::Jacobian* carried) {
    State start;
    if (!predict(grid, j, row, side, points, start)) return std::nullopt;
    const double roll = grid.roll_rad[i], steer = grid.steer_rad[j];
    PointResult p = solve_point(v, roll, steer, options.point, &start, carried);
    if (p.status != PointStatus::solved && points > 1 && predict(grid, j, row, side, 1, start)) {
        keep_better(p, solve_point(v, roll, steer, options.point, &start, carried));
    }
    return p;
}

// One task: the steer sweep at roll_rad[i], written to row[0 .. steer count).
// Forwards, each point continued from those before it, retried from the
// rigid guess if that fails; then backwards over the points still unsolved
// next to a solved one, continued from those after it. The backward pass
// reaches turns that continuation finds and the rigid guess does not (at
// negative steer and high roll the rigid guess needs Ω² < 0, while the
// slipping tyres allow a fast, wide turn), and it never replaces a solved
// point.
void solve_row(const vehicle::Vehicle& v, const MapGrid& grid, std::size_t i, const MapOptions& options,
               PointResult* row) {
    constexpr int kForwards = 1, kBackwards = -1;
    // The backward pass follows turns whose speed climbs steeply as the steer
    // falls (60 to 350 km/h over 2°); a polynomial through more than three
    // points overshoots there.
    constexpr int kBackwardPoints = 3;
    const double roll = grid.roll_rad[i];
    // The inverse Jacobian the last solved point ended with (NaN after a
    // failure), for Newton's chord steps at the next point.
    equilibrium::Jacobian inverse_jacobian = equilibrium::Jacobian::Constant(kNaN);
    equilibrium::Jacobian* carried = options.reuse_jacobian ? &inverse_jacobian : nullptr;
    for (std::size_t j = 0; j < grid.steer_rad.size(); ++j) {
        const double steer = grid.steer_rad[j];
        const std::optional<PointResult> continued =
            solve_continued(v, grid, i, j, row, kForwards, options.extrapolation_points, options, carried);
        if (!continued) {
            row[j] = solve_point(v, roll, steer, options.point, nullptr, carried);
            continue;
        }
        row[j] = *continued;
        if (row[j].status != PointStatus::solved) {
            keep_better(row[j], solve_point(v, roll, steer, options.point, nullptr, carried));
        }
    }
    for (std::size_t j = grid.steer_rad.size(); j-- > 0;) {
        if (row[j].status == PointStatus::solved) continue;
        if (const auto continued = solve_continued(v, grid, i, j, row, kBackwards,
                                                   std::min(options.extrapolation_points, kBackwardPoints), options,
                                                   nullptr)) {
            keep_better(row[j], *continued);
        }
    }
}

}  // namespace

unsigned map_threads(const MapOptions& options) {
    if (options.threads > 0) return options.threads;
    return std::max(1u, std::thread::hardware_concurrency());
}

std::vector<PointResult> solve_map(const vehicle::Vehicle& v, const MapGrid& grid, const MapOptions& options) {
    std::vector<PointResult> results(grid.size());
    const std::size_t rows = grid.roll_rad.size();
    if (results.empty()) return results;

    std::atomic<std::size_t> next_row{0};
    std::mutex report_mutex;  // serialises on_row_done and the first error
    std::size_t rows_done = 0;
    std::exception_ptr error;
    auto work = [&] {
        for (std::size_t i = next_row++; i < rows; i = next_row++) {
            try {
                solve_row(v, grid, i, options, &results[grid.index(i, 0)]);
            } catch (...) {
                const std::lock_guard lock(report_mutex);
                if (!error) error = std::current_exception();
                next_row = rows;  // stop handing out rows
                return;
            }
            const std::lock_guard lock(report_mutex);
            ++rows_done;
            if (options.on_row_done) options.on_row_done(rows_done, rows);
        }
    };

    const unsigned threads = static_cast<unsigned>(std::min<std::size_t>(map_threads(options), rows));
    if (threads <= 1) {
        work();
    } else {
        std::vector<std::jthread> workers;
        workers.reserve(threads);
        for (unsigned t = 0; t < threads; ++t) workers.emplace_back(work);
    }  // jthreads join here
    if (error) std::rethrow_exception(error);
    return results;
}

}  // namespace steadyturn::solver
