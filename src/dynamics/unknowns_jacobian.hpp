#pragma once
// The 15×15 Jacobian ∂e/∂z of the equations of dynamics/equations_of_motion.hpp
// with respect to their unknowns z (nine speed rates, N_r, N_f, each tyre's
// S, F), formed directly in double from the partial velocities instead of by
// AutoDiff through the equations (MODEL.md §12 "Loads").
//
// Every unknown but N enters the equations linearly, and the coefficients
// are Kane's: the acceleration of a point (angular acceleration of a body) is
// linear in the speed rates with the partial velocity v_j (ω_j) as the
// coefficient of ṡ_j, so the rate block is minus the mass matrix
//   ∂e_k/∂ṡ_j = −Σ_b [ m_b v_b,k·v_b,j + ω_b,k·I_b ω_b,j ],
// and the constraint rows take the same partials of the constrained points.
// A tyre's force S c + F n − N ẑ acts at its material point, its moment
// M_z(N) ẑ − f_w sgn(ω_s) N ρ w on its wheel, so S, F and N have the
// partials of those points as coefficients; only M_z and the force law of a
// slipping tyre depend on N non-linearly, and their ∂/∂N comes from one
// forward derivative of the tyre law. Exact (no finite differences); the
// tests compare it with AutoDiff of the equations at general states.

#include <Eigen/Dense>

#include "dynamics/equations_of_motion.hpp"

namespace steadyturn::dynamics {

using UnknownsMatrix = Eigen::Matrix<double, kUnknownCount, kUnknownCount>;

// Both tyres' laws (rear, front) at the kinematics' lagged slips, cambers
// and κ and the loads of z, and their ∂/∂N, from one forward derivative of
// each law (its value is the double evaluation's, bit for bit); zero for a
// rigid tyre. What equations() and unknowns_jacobian() both read.
struct LawsAtLoads {
    std::array<tyre::TyreForces<double>, 2> value, d_load;
};
LawsAtLoads laws_at_loads(const Model& m, const Kinematics<double>& k, const Unknowns<double>& z);

// ∂e/∂z at the unknowns z (only their loads matter) and the kinematics k;
// `laws` (optional): laws_at_loads at the same z.
UnknownsMatrix unknowns_jacobian(const Model& m, const Kinematics<double>& k, const Unknowns<double>& z,
                                 const LawsAtLoads* laws = nullptr);

// The two load columns of J alone, at `laws` (laws_at_loads at the z of
// interest): the only columns that depend on z (through the tyre laws'
// ∂/∂N), so a Jacobian at another z of the same kinematics is refreshed by
// this alone.
void set_load_columns(const Model& m, const Kinematics<double>& k, const LawsAtLoads& laws, UnknownsMatrix& J);

}  // namespace steadyturn::dynamics
