#include "solver/fixed_point.hpp"

#include <array>
#include <cmath>
#include <utility>

#include "equilibrium/tyre_law_derivatives.hpp"

namespace steadyturn::solver {
namespace {

using namespace equilibrium;

// Step 1's unknowns y and equations: the balance rows MODEL.md §6 (1)–(3).
constexpr int kBalanceSize = 7;
constexpr std::array<int, kBalanceSize> kBalanceUnknowns{kOmegaSquared, kLoadRear,         kLoadFront,
                                                         kLateralRear,  kLateralFront,     kLongitudinalRear,
                                                         kLongitudinalFront};
constexpr std::array<int, kBalanceSize> kBalanceEquations{kForceX,  kForceY,  kForceZ,   kMomentX,
                                                          kMomentY, kMomentZ, kFrontSpin};
using BalanceMatrix = Eigen::Matrix<double, kBalanceSize, kBalanceSize>;
using BalanceVector = Eigen::Matrix<double, kBalanceSize, 1>;

// Root of force(s) = target_N by Newton's method from s, where
// force(s) returns the force and its slope. The tyre laws rise with their
// slip below saturation (MODEL.md §6: saturated means the slope is ≤ 0), so
// a non-positive slope, like a diverging iterate, is a failure.
template <class Force>
bool invert_rising(Force&& force, double target_N, double& s, double tolerance_N, int max_steps) {
    for (int k = 0; k < max_steps; ++k) {
        const auto [force_N, slope] = force(s);
        const double gap_N = force_N - target_N;
        if (std::abs(gap_N) <= tolerance_N) return true;
        if (!(slope > 0.0)) return false;
        s -= gap_N / slope;
        if (!std::isfinite(s)) return false;
    }
    return false;
}

// Step 2 for one wheel: λ from F at the current κ, then κ from S at the new λ.
bool invert_tyre(const tyre::Tyre& t, double camber_rad, const WheelUnknowns& u, State& x, double tolerance_N,
                 int max_steps) {
    if (t.kind == tyre::TyreModelKind::rigid) {
        x[u.slip] = 0.0;  // MODEL.md §7: the rigid laws λ = 0, κ = 0
        x[u.kappa] = 0.0;
        return true;
    }
    auto law = [&](double slip, double kappa) { return tyre_law_derivatives(t, slip, camber_rad, x[u.load], kappa); };
    auto lateral = [&](double slip) {
        const TyreLawDerivatives d = law(slip, x[u.kappa]);
        return std::pair{d.value.Fy_N, d.dFy[kLawSlip]};
    };
    if (!invert_rising(lateral, x[u.lateral], x[u.slip], tolerance_N, max_steps)) return false;
    auto longitudinal = [&](double kappa) {
        const TyreLawDerivatives d = law(x[u.slip], kappa);
        return std::pair{d.value.Fx_N, d.dFx[kLawKappa]};
    };
    return invert_rising(longitudinal, x[u.longitudinal], x[u.kappa], tolerance_N, max_steps);
}

}  // namespace

FixedPointSummary fixed_point_solve(const vehicle::Vehicle& v, const vehicle::Configuration& c, State& x,
                                    const FixedPointOptions& options) {
    FixedPointSummary summary;
    const double tolerance_N =
        options.inversion_tolerance_fraction * options.residual_tolerance * residual_scales(v).force_N;
    State r;
    Jacobian J;
    while (true) {
        // Step 3 (the test) on the residual of step 1's linearisation.
        linearise(v, c, x, TyreLaws::vehicle, r, J);
        ++summary.residual_evaluations;
        summary.residual_norm = r.norm();
        if (!std::isfinite(summary.residual_norm)) {
            summary.status = FixedPointStatus::non_finite;
            return summary;
        }
        if (summary.residual_norm < options.residual_tolerance) {
            summary.status = FixedPointStatus::converged;
            return summary;
        }
        if (summary.iterations >= options.max_iterations) {
            summary.status = FixedPointStatus::max_iterations;
            return summary;
        }
        // Step 1: the balance rows are linear in y at fixed slips.
        const BalanceMatrix A = J(kBalanceEquations, kBalanceUnknowns);
        const BalanceVector b = r(kBalanceEquations);
        const Eigen::PartialPivLU<BalanceMatrix> lu(A);
        const BalanceVector dy = lu.solve(-b);
        if (!dy.allFinite() || !(std::abs(lu.determinant()) > 0.0)) {
            summary.status = FixedPointStatus::singular_balance;
            return summary;
        }
        x(kBalanceUnknowns) += dy;
        // Step 2: the tyre laws, inverted at the new loads and forces.
        const std::array<const vehicle::Wheel*, 2> wheels{&v.rear_wheel, &v.front_wheel};
        const std::array<double, 2> cambers{c.rear.camber_rad, c.front.camber_rad};
        bool inverted = true;
        for (int i = 0; i < 2 && inverted; ++i) {
            inverted = invert_tyre(wheels[i]->tyre, cambers[i], kWheelUnknowns[i], x, tolerance_N,
                                   options.max_inversion_steps);
        }
        ++summary.iterations;
        if (!inverted) {
            summary.status = FixedPointStatus::inversion_failed;
            return summary;
        }
    }
}

}  // namespace steadyturn::solver
