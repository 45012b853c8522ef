#pragma once
// A tyre law (MODEL.md §7) and its partial derivatives in the three unknowns
// it depends on, λ, N and κ (the camber is fixed by the configuration), by
// forward-mode automatic differentiation with three directions.
//
// Of the 11 unknowns of MODEL.md §6 only these three of each wheel reach its
// tyre law, so differentiating the Magic Formula once in three directions
// and applying the chain rule (equilibrium/dynamics.hpp) gives the residual's
// Jacobian at a fraction of the cost of carrying all 11 derivatives through
// it. The same derivatives give the saturation test of MODEL.md §6 and the
// 1-D inversions of the fixed-point scheme.

#include <Eigen/Dense>

#include "tyre/scalar_ops.hpp"
#include "tyre/tyre_forces.hpp"
#include "tyre/tyre_model.hpp"
#include "tyre/tyre_params.hpp"

namespace steadyturn::equilibrium {

enum TyreLawInput : int { kLawSlip = 0, kLawLoad, kLawKappa, kTyreLawInputCount };

struct TyreLawDerivatives {
    tyre::TyreForces<double> value;
    // ∂/∂(λ, N, κ) of each output; rigid tyres: all zero.
    Eigen::Matrix<double, 1, kTyreLawInputCount> dFx, dFy, dMz;
};

TyreLawDerivatives tyre_law_derivatives(const tyre::Tyre& t, double slip_rad, double camber_rad, double load_N,
                                        double kappa);

// The two slopes of the saturation test of MODEL.md §6, ∂F_y/∂λ and ∂F_x/∂κ,
// bit for bit the dFy[kLawSlip] and dFx[kLawKappa] of tyre_law_derivatives
// at the same arguments. For the Magic Formula only F_x (along κ) and F_y
// (along λ) are differentiated, each in its one direction (dual components
// never mix, so one component is computed by the same operations as in the
// three-direction duals; M_z, which neither slope needs, is skipped); other
// laws go through tyre_law_derivatives itself.
struct TyreLawSlopes {
    double dFy_dslip, dFx_dkappa;
};
TyreLawSlopes tyre_law_slopes(const tyre::Tyre& t, double slip_rad, double camber_rad, double load_N, double kappa);

// The tyre law at (λ, γ, N, κ) for the scalar type of the residual. For a
// dual number T the derivatives follow by the chain rule from
// tyre_law_derivatives: the law is differentiated in its three directions,
// not in all of T's.
template <class T>
tyre::TyreForces<T> tyre_law(const tyre::Tyre& t, const T& slip_rad, double camber_rad, const T& load_N,
                             const T& kappa) {
    if constexpr (tyre::DualNumber<T>) {
        const TyreLawDerivatives d =
            tyre_law_derivatives(t, slip_rad.value(), camber_rad, load_N.value(), kappa.value());
        auto chain = [&](double value, const Eigen::Matrix<double, 1, kTyreLawInputCount>& gradient) {
            T out = slip_rad;
            out.value() = value;
            out.derivatives() = gradient[kLawSlip] * slip_rad.derivatives() +
                                gradient[kLawLoad] * load_N.derivatives() + gradient[kLawKappa] * kappa.derivatives();
            return out;
        };
        return {chain(d.value.Fx_N, d.dFx), chain(d.value.Fy_N, d.dFy), chain(d.value.Mz_Nm, d.dMz)};
    } else {
        return tyre::tyre_forces(t, slip_rad, T(camber_rad), load_N, kappa);
    }
}

}  // namespace steadyturn::equilibrium
