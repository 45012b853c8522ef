// The exact A = ∂ẋ/∂x of dynamics::linearise (two passes: the directions
// φ, δ, then the other states with the pose and partial velocities as plain
// doubles) equals forward AutoDiff in every state direction through the whole model
// (linearise_by_full_autodiff below), at general non-steady states:
// rigid tyres (the benchmark), Magic Formula tyres with lag and rolling
// resistance (the default motorcycle), linear tyres with lag, free and fixed
// control. Both routes are exact; they differ by round-off only.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <random>

#include <unsupported/Eigen/AutoDiff>

#include "support/default_bike.hpp"
#include "dynamics/load_solve.hpp"
#include "dynamics/rate_of.hpp"
#include "dynamics/state_derivative.hpp"
#include "io/vehicle_loader.hpp"
#include "support/files.hpp"
#include "support/random_state.hpp"
#include "support/reference_vehicles.hpp"

namespace steadyturn::dynamics {
namespace {

// The reference: forward AutoDiff in every state direction through
// everything (the pose and partial velocities included), through the same
// load solve and implicit step. Here, not in the library: only this test
// uses it, and its 11-wide instantiation of the model is a sizeable
// compile.
using DualX = Eigen::AutoDiffScalar<Eigen::Matrix<double, kMaxStateSize, 1>>;

DynState<DualX> seeded_state(const StateVector& x) {
    const Eigen::Index n = x.size();
    DynState<DualX> xd(n);
    for (Eigen::Index i = 0; i < n; ++i) xd[i] = DualX(x[i], kMaxStateSize, i);
    return xd;
}

bool linearise_by_full_autodiff(const Model& m, const StateVector& x, StateVector& rate, SystemMatrix& A,
                                SpeedJacobian* speeds) {
    const std::optional<Kinematics<DualX>> k = kinematics<DualX>(m, seeded_state(x));
    if (!k) return false;
    LoadSolve solved;
    solved.kinematics = k->values();
    if (!solve_loads_from_kinematics(m, nullptr, true, solved)) return false;
    // The solved unknowns as constants: the implicit step carries their derivatives.
    const Unknowns<DualX> e = equations(m, *k, solved.z);
    const Unknowns<DualX> z = implicit_step<DualX>(solved.z, solved.lu, e);
    const DynState<DualX> r = rate_of(m, *k, z);
    const int n = m.layout.size;
    rate.resize(n);
    A.resize(n, n);
    for (int i = 0; i < n; ++i) {
        rate[i] = r[i].value();
        A.row(i) = r[i].derivatives().head(n).transpose();
    }
    if (speeds != nullptr) {
        speeds->resize(kSpeedCount, n);
        for (int i = 0; i < kSpeedCount; ++i) speeds->row(i) = k->speeds[i].derivatives().head(n).transpose();
    }
    return true;
}

// Per row, relative to the row's largest entry (the entries of a row share
// units): sums of products carry ~1e3–1e4 ε of it.
constexpr double kRowRelativeTolerance = 1e-12;

// The largest row-relative difference over the trials (for the report).
double expect_same_state_jacobian(const vehicle::Vehicle& v, Control control) {
    const Model m = make_model(v, control, 0.9, 12.0, 0.03);
    std::mt19937 random(20261216);
    double worst = 0.0;
    for (int trial = 0; trial < 10; ++trial) {
        const StateVector x = test::random_state(m, v, random);
        StateVector rate_new, rate_ref;
        SystemMatrix A_new, A_ref;
        SpeedJacobian speeds_new, speeds_ref;
        const bool new_ok = linearise(m, x, rate_new, A_new, &speeds_new);
        const bool ref_ok = linearise_by_full_autodiff(m, x, rate_ref, A_ref, &speeds_ref);
        EXPECT_TRUE(new_ok) << "trial " << trial;
        EXPECT_TRUE(ref_ok) << "trial " << trial;
        if (!new_ok || !ref_ok) return worst;
        EXPECT_EQ(A_new.rows(), A_ref.rows());
        EXPECT_EQ(A_new.cols(), A_ref.cols());
        if (A_new.rows() != A_ref.rows() || A_new.cols() != A_ref.cols()) return worst;
        // The values come from the same double solve.
        EXPECT_EQ((rate_new - rate_ref).cwiseAbs().maxCoeff(), 0.0) << "trial " << trial;
        for (Eigen::Index i = 0; i < A_ref.rows(); ++i) {
            const double scale = A_ref.row(i).cwiseAbs().maxCoeff();
            if (scale == 0.0) {
                EXPECT_EQ(A_new.row(i).cwiseAbs().maxCoeff(), 0.0) << "trial " << trial << " row " << i;
                continue;
            }
            const double error = (A_new.row(i) - A_ref.row(i)).cwiseAbs().maxCoeff() / scale;
            worst = std::max(worst, error);
            EXPECT_LE(error, kRowRelativeTolerance) << "trial " << trial << " row " << i << "\nnew       "
                                                    << A_new.row(i) << "\nreference " << A_ref.row(i);
        }
        for (int i = 0; i < kSpeedCount; ++i) {
            const double scale = speeds_ref.row(i).cwiseAbs().maxCoeff();
            EXPECT_LE((speeds_new.row(i) - speeds_ref.row(i)).cwiseAbs().maxCoeff(), kRowRelativeTolerance * scale)
                << "trial " << trial << " speed " << i;
        }
    }
    return worst;
}

using test::default_bike;
using test::default_bike_on_linear_tyres;

TEST(StateJacobian, RigidTyresBenchmark) {
    const double free = expect_same_state_jacobian(test::benchmark_bicycle(), Control::free);
    const double fixed = expect_same_state_jacobian(test::benchmark_bicycle(), Control::fixed);
    std::printf("benchmark bicycle: worst row-relative |ΔA| %.2e (free), %.2e (fixed)\n", free, fixed);
}

TEST(StateJacobian, MagicFormulaDefaultBike) {
    const double free = expect_same_state_jacobian(default_bike(), Control::free);
    const double fixed = expect_same_state_jacobian(default_bike(), Control::fixed);
    std::printf("default bike (Magic Formula, lag): worst row-relative |ΔA| %.2e (free), %.2e (fixed)\n", free,
                fixed);
}

TEST(StateJacobian, LinearTyresDefaultBike) {
    const vehicle::Vehicle v = default_bike_on_linear_tyres();
    const double free = expect_same_state_jacobian(v, Control::free);
    std::printf("default bike, linear tyres: worst row-relative |ΔA| %.2e (free)\n", free);
}

}  // namespace
}  // namespace steadyturn::dynamics
