// A = ∂ẋ/∂x (MODEL.md §12) in two forward-AutoDiff passes over the same
// equations, each through the same implicit step on the solved loads (their
// value and LU in double), so A is exact (dynamics/state_derivative.hpp):
//
//   coordinates (φ, δ): the pose and partial velocities depend on them, so
//     everything is 2-wide; the state's speeds are constants, the dependent
//     ones (μ̇, and u, v, r, ω_s,f of rigid tyres) follow the pose;
//   rates (every other state: speeds and lags): the pose and partials are
//     plain doubles (the values of the first pass's), only what the speeds
//     and lags reach carries derivatives, n − 2 of them at most (9).
//
// The state's coordinates come first (state_layout keeps Component order),
// so the first pass gives A's first columns and the second the rest.

#include "dynamics/state_derivative.hpp"

#include <cassert>

#include <unsupported/Eigen/AutoDiff>

#include "dynamics/load_solve.hpp"
#include "dynamics/rate_of.hpp"

namespace steadyturn::dynamics {
namespace {

// At most φ and δ; at most the other nine components.
constexpr int kCoordinateCount = 2;
constexpr int kRateCount = kMaxStateSize - kCoordinateCount;
using DualQ = Eigen::AutoDiffScalar<Eigen::Matrix<double, kCoordinateCount, 1>>;
using DualR = Eigen::AutoDiffScalar<Eigen::Matrix<double, kRateCount, 1>>;

static_assert(kRoll == 0 && kSteer == 1, "the coordinates lead the state");

int coordinates_in(const StateLayout& L) { return L.has(kSteer) ? 2 : 1; }

// x with the directions [first, first + count) seeded into D's slots
// 0…count−1, the rest constants.
template <class D>
DynState<D> seeded(const StateVector& x, int first, int count) {
    DynState<D> xd(x.size());
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        const bool seed = i >= first && i < first + count;
        xd[i] = seed ? D(x[i], D::DerType::RowsAtCompileTime, i - first) : D(x[i]);
    }
    return xd;
}

// Each slipping tyre's law at the solved load (a constant: the implicit step
// carries the loads' derivatives), differentiated in its three inputs λ′, γ,
// κ at their values, once for both passes.
using DualTyre = Eigen::AutoDiffScalar<Eigen::Matrix<double, 3, 1>>;
using LawsByInputs = std::array<tyre::TyreForces<DualTyre>, 2>;

LawsByInputs laws_by_inputs(const Model& m, const Kinematics<DualQ>& k, const Unknowns<double>& z) {
    LawsByInputs laws;
    for (int i = 0; i < 2; ++i) {
        const tyre::Tyre& t = eom_detail::tyre_of(m, i);
        if (is_rigid(t)) continue;  // not read for a rigid tyre
        laws[i] = tyre::tyre_forces<DualTyre>(t, DualTyre(k.force_slip[i].value(), 3, 0),
                                              DualTyre(eom_detail::wheel_of(k.pose, i).camber.value(), 3, 1),
                                              DualTyre(z[eom_detail::kWheelSlots[i].load]),
                                              DualTyre(k.kappa[i].value(), 3, 2));
    }
    return laws;
}

// The laws chained into one pass's directions: d law = Σ ∂law/∂input d input
// (in the rates' pass γ, a pose quantity, is a constant).
template <class S, class P>
std::array<tyre::TyreForces<S>, 2> chained(const Model& m, const Kinematics<S, P>& k, const LawsByInputs& laws) {
    std::array<tyre::TyreForces<S>, 2> out;
    for (int i = 0; i < 2; ++i) {
        if (is_rigid(eom_detail::tyre_of(m, i))) {
            out[i] = {S(0.0), S(0.0), S(0.0)};
            continue;
        }
        const P& camber = eom_detail::wheel_of(k.pose, i).camber;
        auto chain = [&](const DualTyre& law) {
            const auto& d = law.derivatives();
            S r(law.value(), d[0] * k.force_slip[i].derivatives());
            if constexpr (DualNumber<P>) r.derivatives() += d[1] * camber.derivatives();
            r.derivatives() += d[2] * k.kappa[i].derivatives();
            return r;
        };
        out[i] = {chain(laws[i].Fx_N), chain(laws[i].Fy_N), chain(laws[i].Mz_Nm)};
    }
    return out;
}

// ẋ of one pass: the equations at the solved unknowns, the implicit step.
template <class S, class P>
DynState<S> rate_by_pass(const Model& m, const LoadSolve& solve, const Kinematics<S, P>& k,
                         const LawsByInputs& laws) {
    const std::array<tyre::TyreForces<S>, 2> chained_laws = chained(m, k, laws);
    const Unknowns<S> e = equations(m, k, solve.z, &chained_laws);
    return rate_of(m, k, implicit_step<S>(solve.z, solve.lu, e));
}

}  // namespace

bool linearise(const Model& m, const StateVector& x, StateVector& rate, SystemMatrix& A, SpeedJacobian* speeds,
               const LoadGuess* guess) {
    const int n = m.layout.size;
    const int q = coordinates_in(m.layout);
    // Locked steer drops δ̇ with δ: at most nine other states either way.
    assert(n - q <= kRateCount);
    // Large (the partial velocities): built in place.
    Kinematics<DualQ> by_coordinates;
    if (!kinematics_into(m, seeded<DualQ>(x, 0, q), by_coordinates)) return false;
    // The loads at the values of those kinematics (no second pose in double).
    LoadSolve solved;
    solved.kinematics = by_coordinates.values();
    if (!solve_loads_from_kinematics(m, guess, true, solved)) return false;
    Kinematics<DualR, double> by_rates;
    by_rates.pose = solved.kinematics.pose;
    by_rates.partials = solved.kinematics.partials;
    kinematics_from_pose(m, seeded<DualR>(x, q, n - q), by_rates);

    const LawsByInputs laws = laws_by_inputs(m, by_coordinates, solved.z);
    const DynState<DualQ> rq = rate_by_pass(m, solved, by_coordinates, laws);
    const DynState<DualR> rr = rate_by_pass(m, solved, by_rates, laws);
    rate.resize(n);
    A.resize(n, n);
    for (int i = 0; i < n; ++i) {
        rate[i] = rq[i].value();
        A.row(i).head(q) = rq[i].derivatives().head(q).transpose();
        A.row(i).tail(n - q) = rr[i].derivatives().head(n - q).transpose();
    }
    if (speeds != nullptr) {
        speeds->resize(kSpeedCount, n);
        for (int i = 0; i < kSpeedCount; ++i) {
            speeds->row(i).head(q) = by_coordinates.speeds[i].derivatives().head(q).transpose();
            speeds->row(i).tail(n - q) = by_rates.speeds[i].derivatives().head(n - q).transpose();
        }
    }
    return true;
}

}  // namespace steadyturn::dynamics
