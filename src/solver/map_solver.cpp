#include "solver/map_solver.hpp"

#include <algorithm>
#include <cmath>
#include <thread>
#include <vector>

#include "dynamics/relative_equilibrium.hpp"
#include "solver/arc_point.hpp"
#include "solver/ordered_rows.hpp"

namespace steadyturn::solver {
namespace {

// Lagrange's polynomial through the run of up to `points` solved points just
// before j (MapOptions::extrapolation_points, or speed_extrapolation_points),
// evaluated at the grid's value j (`axis`: its steers or speeds): a start
// O(hⁿ) from the root, closer than the arc's interpolant. `value_of(point)`
// is what is extrapolated. False when the point before j is not solved.
template <class Vector, class ValueOf>
bool predict(const std::vector<double>& axis, std::size_t j, const PointResult* row, int points, Vector& start,
             ValueOf&& value_of) {
    std::vector<std::size_t> nodes;
    for (std::size_t k = j; k-- > 0 && static_cast<int>(nodes.size()) < points && row[k].status == PointStatus::solved;) {
        nodes.push_back(k);
    }
    if (nodes.empty()) return false;
    start.setZero();
    for (const std::size_t k : nodes) {
        double weight = 1.0;
        for (const std::size_t m : nodes) {
            if (m != k) weight *= (axis[j] - axis[m]) / (axis[k] - axis[m]);
        }
        start += weight * value_of(row[k]);
    }
    return true;
}

// One task: the points of roll_rad[i], written to row[0 .. columns), all
// read off one principal arc traced at that roll.
void solve_row(const vehicle::Vehicle& v, const MapGrid& grid, std::size_t i, const MapOptions& options,
               PointResult* row) {
    const double roll = grid.roll_rad[i];
    if (grid.axis == MapAxis::steer && !on_principal_arc(v, roll, 0.0)) {
        // Rigid tyres or φ = 0: solve_point solves each point directly.
        for (std::size_t j = 0; j < grid.columns(); ++j) row[j] = solve_point(v, roll, grid.steer_rad[j], options.point);
        return;
    }
    if (roll == 0.0) {
        // MODEL.md §6: upright, any speed is straight running.
        for (std::size_t j = 0; j < grid.columns(); ++j) {
            row[j] = unsolved_point(v, roll, kNaN, PointStatus::no_steady_turn, NoTurnReason::straight_running);
        }
        return;
    }
    // Speed rows need the low-speed side of the arc only down to the row's
    // lowest speed (the same points, bit for bit: ArcOptions).
    ArcOptions arc_options = options.point.arc;
    if (grid.axis == MapAxis::speed) arc_options.speed_low_side_as_needed = true;
    PrincipalArc arc(v, roll, arc_options);
    // The relative-equilibrium check of each solved point, here with the
    // row's load Jacobian as its chord (dynamics/relative_equilibrium.hpp).
    PointOptions point_options = options.point;
    point_options.relative_equilibrium_check = false;
    dynamics::CheckChord check_chord;
    // The configuration each point was solved in, for its check.
    SolvedConfiguration configuration;
    const auto checked = [&](PointResult p) {
        if (options.point.relative_equilibrium_check && p.status == PointStatus::solved) {
            p.check_relative_equilibrium =
                dynamics::relative_equilibrium_check(v, p, &check_chord, configuration ? &*configuration : nullptr);
        }
        return p;
    };
    equilibrium::State predicted;
    // Speed rows: the speed Newton's (x, δ) start.
    ArcVector predicted_turn;
    const auto solution = [](const PointResult& p) { return p.solution; };
    const auto turn = [](const PointResult& p) {
        ArcVector z;
        z << p.solution, p.steer_rad;
        return z;
    };
    // Speed rows extrapolate in ln V: Ω² falls like 1/V² and the drive force
    // grows like V², whose n-th derivatives in ln V are 2ⁿ times the function
    // while in V they grow like (n+1)!/Vⁿ; at 50 km/h and steps of 1.15 km/h
    // the start is 1e-8 from the root instead of 1e-6.
    std::vector<double> log_speed(grid.speed_mps.size());
    std::transform(grid.speed_mps.begin(), grid.speed_mps.end(), log_speed.begin(),
                   [](double speed) { return std::log(speed); });
    for (std::size_t j = 0; j < grid.columns(); ++j) {
        if (grid.axis == MapAxis::speed) {
            const bool has_prediction =
                predict(log_speed, j, row, options.speed_extrapolation_points, predicted_turn, turn);
            row[j] = checked(solve_speed_on_arc(v, arc, grid.speed_mps[j], point_options, nullptr,
                                                has_prediction ? &predicted_turn : nullptr, &configuration));
            continue;
        }
        const bool has_prediction =
            predict(grid.steer_rad, j, row, options.extrapolation_points, predicted, solution);
        row[j] = checked(solve_steer_on_arc(v, arc, grid.steer_rad[j], point_options, nullptr,
                                            has_prediction ? &predicted : nullptr, &configuration));
    }
    if (grid.columns() > 0) row[0].residual_evaluations += arc.seed_evaluations();
}

}  // namespace

unsigned map_threads(const MapOptions& options) {
    if (options.threads > 0) return options.threads;
    return std::max(1u, std::thread::hardware_concurrency());
}

void stream_map(const vehicle::Vehicle& v, const MapGrid& grid, const MapOptions& options,
                const MapRowFormatter& format, const MapRowWriter& write) {
    const std::size_t rows = grid.columns() == 0 ? 0 : grid.roll_rad.size();
    const auto produce = [&](std::size_t i, std::string& text) {
        std::vector<PointResult> points(grid.columns());
        solve_row(v, grid, i, options, points.data());
        format(i, points, text);
    };
    const auto consume = [&](std::size_t i, std::string_view text) {
        write(i, text);
        if (options.on_row_done) options.on_row_done(i + 1, rows);
    };
    for_rows_in_order(rows, map_threads(options), produce, consume);
}

std::vector<PointResult> solve_map(const vehicle::Vehicle& v, const MapGrid& grid, const MapOptions& options) {
    std::vector<PointResult> results(grid.size());
    // Each row is copied to its place by its own worker; nothing to write.
    const auto keep = [&](std::size_t i, const std::vector<PointResult>& points, std::string&) {
        std::copy(points.begin(), points.end(), results.begin() + static_cast<std::ptrdiff_t>(grid.index(i, 0)));
    };
    stream_map(v, grid, options, keep, [](std::size_t, std::string_view) {});
    return results;
}

}  // namespace steadyturn::solver
