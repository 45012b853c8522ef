#pragma once
// The AutoDiff scalar the equilibrium uses (11 unknowns, MODEL.md §6), and
// the tyre inputs seeded as its first four directions.

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "tyre/magic_formula.hpp"

namespace steadyturn::test {

using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, 11, 1>>;

// Derivative directions of the tyre inputs.
enum TyreInput : int { kSlip = 0, kCamber = 1, kLoad = 2, kKappa = 3 };

inline Dual seeded(double value, TyreInput direction) {
    return Dual(value, Dual::DerType::RowsAtCompileTime, direction);
}

// Magic Formula forces with derivatives with respect to (λ, γ, Fz, κ).
inline tyre::TyreForces<Dual> magic_formula_dual(const tyre::MagicFormulaParams& p, double slip_rad,
                                                 double camber_rad, double load_N, double kappa) {
    return tyre::magic_formula(p, seeded(slip_rad, kSlip), seeded(camber_rad, kCamber), seeded(load_N, kLoad),
                               seeded(kappa, kKappa));
}

}  // namespace steadyturn::test
