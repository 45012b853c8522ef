// The map solver (solver/map_solver.hpp) in the library: a grid that crosses
// the edges of the steady-turn region finishes, labels the points without a
// steady turn and solves the rest as independent solves do; Newton and the
// seed's fixed-point scheme agree wherever both converge, and Newton solves
// every point the fixed-point scheme solves.

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "support/default_bike.hpp"
#include "io/point_columns.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/map_solver.hpp"
#include "support/files.hpp"
#include "support/reference_vehicles.hpp"
#include "support/point_compare.hpp"
#include "support/relative.hpp"

namespace steadyturn {
namespace {

using solver::MapGrid;
using solver::NoTurnReason;
using solver::PointResult;
using solver::PointStatus;
using test::deg;
using test::expect_same_point;
using test::zero_scales;

using test::default_bike;

std::vector<double> range_rad(double start_deg, double end_deg, double step_deg) {
    std::vector<double> values;
    for (double x = start_deg; x <= end_deg + 1e-9; x += step_deg) values.push_back(deg(x));
    return values;
}

// Roll up to 65° crosses the rear tyre's saturation: from 60° no steer has
// an admissible root and every point of those rows carries the bound that
// empties the arc (MODEL.md §6: the rear tyre's grip margin is negative at
// every slip); below, every point of the principal arc is solved, the
// countersteered ones included (the camber force holds them).
TEST(MapSolver, UnsolvableRegionIsLabelledAndTheRestIsSolved) {
    const auto v = default_bike();
    const MapGrid grid = MapGrid::roll_by_steer(range_rad(30.0, 65.0, 5.0), range_rad(-2.0, 4.0, 1.0));
    const std::vector<PointResult> map = solver::solve_map(v, grid, {});
    ASSERT_EQ(map.size(), grid.size());
    const auto scale = zero_scales(map);
    int negative_steer_solved = 0;
    for (std::size_t i = 0; i < grid.roll_rad.size(); ++i) {
        for (std::size_t j = 0; j < grid.steer_rad.size(); ++j) {
            const PointResult& p = map[grid.index(i, j)];
            const double roll = grid.roll_rad[i], steer = grid.steer_rad[j];
            EXPECT_EQ(p.roll_rad, roll);
            EXPECT_EQ(p.steer_rad, steer);
            if (roll >= deg(60.0)) {
                EXPECT_EQ(p.status, PointStatus::no_steady_turn) << roll << " " << steer;
                EXPECT_EQ(p.reason, NoTurnReason::tyre_saturated_rear) << roll << " " << steer;
                EXPECT_FALSE(std::isfinite(p.speed_mps));  // no numbers for an unsolved point
                EXPECT_TRUE(std::isfinite(p.pitch_rad));   // the geometry is still given
                continue;
            }
            ASSERT_EQ(p.status, PointStatus::solved) << roll << " " << steer;
            negative_steer_solved += steer < 0.0;
            // The same turn as `point` alone: 1e-10, both are polished far below it.
            expect_same_point(p, solver::solve_point(v, roll, steer), 1e-10, scale);
        }
    }
    EXPECT_EQ(negative_steer_solved, 12);  // steer −2° and −1° at 30–55° roll
}

// Any split of the rows over threads gives the same numbers, bit for bit.
TEST(MapSolver, ResultsDoNotDependOnTheThreadCount) {
    const auto v = default_bike();
    const MapGrid grid = MapGrid::roll_by_steer(range_rad(5.0, 40.0, 5.0), range_rad(-1.0, 6.0, 0.5));
    solver::MapOptions one, three;
    one.threads = 1;
    three.threads = 3;
    const auto a = solver::solve_map(v, grid, one);
    const auto b = solver::solve_map(v, grid, three);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        EXPECT_EQ(a[k].status, b[k].status);
        EXPECT_EQ(a[k].residual_evaluations, b[k].residual_evaluations);
        for (int u = 0; u < equilibrium::kSize; ++u) {
            EXPECT_TRUE(a[k].solution[u] == b[k].solution[u] || (std::isnan(a[k].solution[u]) && std::isnan(b[k].solution[u])));
        }
    }
}

// Both methods stop at ‖r‖ < 1e-10 (MODEL.md §6); Newton polishes further,
// the fixed-point scheme does not, so they agree to ~1e-9: 1e-8 relative.
TEST(MapMethods, NewtonSolvesWhatFixedPointSolvesAndTheyAgree) {
    const auto v = default_bike();
    const MapGrid grid = MapGrid::roll_by_steer(range_rad(5.0, 65.0, 10.0), range_rad(-2.0, 6.0, 1.0));
    solver::MapOptions newton, fixed_point;
    fixed_point.point.method = solver::SolveMethod::fixed_point;
    const auto n = solver::solve_map(v, grid, newton);
    const auto f = solver::solve_map(v, grid, fixed_point);
    const auto scale = zero_scales(n);
    int both = 0;
    for (std::size_t k = 0; k < n.size(); ++k) {
        if (f[k].status != PointStatus::solved) continue;
        ASSERT_EQ(n[k].status, PointStatus::solved) << "fixed-point solves roll " << n[k].roll_rad << " steer "
                                                    << n[k].steer_rad << ", Newton does not";
        ++both;
        expect_same_point(n[k], f[k], 1e-8, scale);
        // The arc's interpolant can already be solved (a node at that δ):
        // then no pass is needed, but the residual was evaluated.
        EXPECT_GE(f[k].residual_evaluations, std::max(1, f[k].iterations));
        EXPECT_LT(f[k].residual_norm, 1e-10);
    }
    EXPECT_GT(both, 30);  // most of the 63 points have a steady turn
}

}  // namespace
}  // namespace steadyturn
