#pragma once
// Cossalter's linear tyre, MODEL.md §7: forces proportional to the load,
//   F = N (k_λ λ + k_γ γ),  S = N k_κ κ,  M_z = −t_p F + k_tw γ N.
// Same signature and sign convention (MODEL.md §1) as magic_formula().

#include "tyre/tyre_forces.hpp"
#include "tyre/tyre_params.hpp"

namespace steadyturn::tyre {

template <class T>
TyreForces<T> linear_tyre(const LinearTyreParams& p, const T& slip_rad, const T& camber_rad, const T& load_N,
                          const T& kappa) {
    const T Fy = T(load_N * (p.slip_stiffness_per_rad * slip_rad + p.camber_stiffness_per_rad * camber_rad));
    const T Fx = T(load_N * p.kappa_stiffness * kappa);
    const T Mz = T(-p.pneumatic_trail_m * Fy + p.twisting_m_per_rad * camber_rad * load_N);
    return {Fx, Fy, Mz};
}

}  // namespace steadyturn::tyre
