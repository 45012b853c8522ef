// The residual's Jacobian from automatic differentiation equals central
// finite differences of the residual (STYLE.md: exact Jacobians are checked
// against finite differences), at a solved state and away from it.

#include <gtest/gtest.h>

#include "equilibrium/residual.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/point_solver.hpp"
#include "support/files.hpp"
#include "support/reference_vehicles.hpp"

namespace steadyturn {
namespace {

using equilibrium::Jacobian;
using equilibrium::State;

void expect_jacobian_matches_differences(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                                         const State& x) {
    State r;
    Jacobian J;
    equilibrium::linearise(v, c, x, equilibrium::TyreLaws::vehicle, r, J);
    EXPECT_LT((r - equilibrium::residual(v, c, x)).norm(), 1e-15);
    for (int k = 0; k < equilibrium::kSize; ++k) {
        // Step: ~eps^(1/3) of the unknown's size balances truncation (h²)
        // against round-off (eps/h); the tolerance is a few times that error.
        const double h = 1e-5 * std::max(1.0, std::abs(x[k]));
        State xp = x, xm = x;
        xp[k] += h;
        xm[k] -= h;
        const State column = (equilibrium::residual(v, c, xp) - equilibrium::residual(v, c, xm)) / (2.0 * h);
        EXPECT_LT((column - J.col(k)).norm(), 1e-6 * std::max(1.0, column.norm())) << "unknown " << k;
    }
}

TEST(ResidualJacobian, AutoDiffEqualsFiniteDifferencesOnTheDefaultBike) {
    const auto v = io::load_vehicle_file(test::source_path("params/sport-touring-650.yaml")).vehicle;
    for (auto [roll, steer] : {std::pair{35.0, 3.0}, std::pair{10.0, 1.0}, std::pair{-45.0, -4.0}}) {
        const auto p = solver::solve_point(v, test::deg(roll), test::deg(steer));
        ASSERT_EQ(p.status, solver::PointStatus::solved);
        const auto c = vehicle::configure(v, p.roll_rad, p.steer_rad);
        expect_jacobian_matches_differences(v, *c, p.solution);
        // Away from the solution, with driving slip on both tyres.
        State x = p.solution;
        x[equilibrium::kSlipRear] *= 1.7;
        x[equilibrium::kSlipFront] += 0.01;
        x[equilibrium::kKappaRear] = 0.02;
        x[equilibrium::kKappaFront] = -0.01;
        x[equilibrium::kOmegaSquared] *= 0.8;
        expect_jacobian_matches_differences(v, *c, x);
    }
}

}  // namespace
}  // namespace steadyturn
