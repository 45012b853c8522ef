// The directly formed Jacobian of the dynamic equations with respect to their
// unknowns (dynamics/unknowns_jacobian.hpp: mass matrix from the partial
// velocities, tyre loads, contact rows) equals forward AutoDiff of the
// equations themselves (dynamics/equations_of_motion.hpp), at general
// non-steady states and unknowns: rigid tyres (the benchmark), Magic Formula
// tyres with lag and rolling resistance (the default motorcycle), linear
// tyres, free and fixed control; and only its load columns depend on the
// unknowns (dynamics::set_load_columns refreshes them alone).

#include <gtest/gtest.h>

#include <random>

#include <Eigen/Dense>
#include <unsupported/Eigen/AutoDiff>

#include "support/default_bike.hpp"
#include "dynamics/state_derivative.hpp"
#include "dynamics/unknowns_jacobian.hpp"
#include "io/vehicle_loader.hpp"
#include "support/files.hpp"
#include "support/random_state.hpp"
#include "support/reference_vehicles.hpp"

namespace steadyturn::dynamics {
namespace {

using DualZ = Eigen::AutoDiffScalar<Eigen::Matrix<double, kUnknownCount, 1>>;

UnknownsMatrix autodiff_jacobian(const Model& m, const Kinematics<double>& k, const Unknowns<double>& z) {
    const Kinematics<DualZ> kd = k.cast<DualZ>();
    Unknowns<DualZ> zd;
    for (int i = 0; i < kUnknownCount; ++i) zd[i] = DualZ(z[i], kUnknownCount, i);
    const Unknowns<DualZ> e = equations(m, kd, zd);
    UnknownsMatrix J;
    for (int i = 0; i < kUnknownCount; ++i) J.row(i) = e[i].derivatives().transpose();
    return J;
}

// Both are exact; they differ by the round-off of sums of products of the
// row's largest coefficient: 1e-12 of it is ~1e4 ε.
constexpr double kRowRelativeTolerance = 1e-12;

void expect_same_jacobian(const vehicle::Vehicle& v, Control control) {
    const Model m = make_model(v, control, 0.9, 12.0, 0.03);
    std::mt19937 random(20261215);
    std::uniform_real_distribution<double> rate(-2.0, 2.0), unit(-1.0, 1.0);  // the unknowns, after the state
    const double weight_N = v.total_mass_kg() * v.gravity_mps2;
    for (int trial = 0; trial < 10; ++trial) {
        const StateVector x = test::random_state(m, v, random);
        const std::optional<Kinematics<double>> k = kinematics<double>(m, DynState<double>(x));
        ASSERT_TRUE(k.has_value());
        Unknowns<double> z;
        for (int i = 0; i < kSpeedCount; ++i) z[i] = rate(random);
        z[kLoadRear] = weight_N * (0.5 + 0.2 * unit(random));
        z[kLoadFront] = weight_N * (0.5 + 0.2 * unit(random));
        for (int i = kLongitudinalRear; i < kUnknownCount; ++i) z[i] = 0.2 * weight_N * unit(random);
        const UnknownsMatrix direct = unknowns_jacobian(m, *k, z);
        const UnknownsMatrix reference = autodiff_jacobian(m, *k, z);
        // Only the load columns depend on z: a Jacobian formed at other
        // unknowns and refreshed there (what the load solve does at its
        // solution) is the same matrix, bit for bit.
        Unknowns<double> other = z;
        other[kLoadRear] *= 1.3;
        other[kLoadFront] *= 0.7;
        other.head<kSpeedCount>() *= -1.0;
        other.tail<kUnknownCount - kLongitudinalRear>() *= 0.5;
        UnknownsMatrix refreshed = unknowns_jacobian(m, *k, other);
        set_load_columns(m, *k, laws_at_loads(m, *k, z), refreshed);
        EXPECT_EQ((refreshed - direct).cwiseAbs().maxCoeff(), 0.0) << "trial " << trial;
        for (int i = 0; i < kUnknownCount; ++i) {
            const double scale = reference.row(i).cwiseAbs().maxCoeff();
            ASSERT_GT(scale, 0.0) << "row " << i;
            EXPECT_LE((direct.row(i) - reference.row(i)).cwiseAbs().maxCoeff(), kRowRelativeTolerance * scale)
                << "trial " << trial << " row " << i << "\ndirect    " << direct.row(i) << "\nreference "
                << reference.row(i);
        }
    }
}

using test::default_bike;
using test::default_bike_on_linear_tyres;

TEST(UnknownsJacobian, RigidTyresBenchmark) {
    expect_same_jacobian(test::benchmark_bicycle(), Control::free);
    expect_same_jacobian(test::benchmark_bicycle(), Control::fixed);
}

TEST(UnknownsJacobian, MagicFormulaDefaultBike) {
    expect_same_jacobian(default_bike(), Control::free);
    expect_same_jacobian(default_bike(), Control::fixed);
}

TEST(UnknownsJacobian, LinearTyresDefaultBike) {
    const vehicle::Vehicle v = default_bike_on_linear_tyres();
    expect_same_jacobian(v, Control::free);
}

}  // namespace
}  // namespace steadyturn::dynamics
