#pragma once
// The 11 unknowns of the steady-turn equilibrium, MODEL.md §6, and the order
// of the residual's equations. Ω² (not Ω) is the unknown: every inertial and
// aerodynamic term is linear in it, and iterates may pass through Ω² < 0.

#include <Eigen/Dense>

namespace steadyturn::equilibrium {

enum Unknown : int {
    kOmegaSquared = 0,  // Ω², rad²/s²
    kSlipRear,          // λ_r, rad
    kSlipFront,         // λ_f, rad
    kLoadRear,          // N_r, N (upwards on the tyre)
    kLoadFront,         // N_f
    kLateralRear,       // F_r, N (along n)
    kLateralFront,      // F_f
    kLongitudinalRear,  // S_r, N (along c, driving positive)
    kLongitudinalFront, // S_f
    kKappaRear,         // κ_r
    kKappaFront,        // κ_f
    kUnknownCount
};

enum Equation : int {
    kForceX = 0, kForceY, kForceZ,      // MODEL.md §6 (1)
    kMomentX, kMomentY, kMomentZ,       // MODEL.md §6 (2), about the rear contact
    kFrontSpin,                         // MODEL.md §6 (3)
    kLawLateralRear, kLawLateralFront,  // MODEL.md §6 (4), tyre laws
    kLawLongitudinalRear, kLawLongitudinalFront,
    kEquationCount
};

// The unknowns of one wheel, rear then front.
struct WheelUnknowns {
    int slip, load, lateral, longitudinal, kappa;
};
inline constexpr WheelUnknowns kWheelUnknowns[2] = {
    {kSlipRear, kLoadRear, kLateralRear, kLongitudinalRear, kKappaRear},
    {kSlipFront, kLoadFront, kLateralFront, kLongitudinalFront, kKappaFront},
};

static_assert(static_cast<int>(kUnknownCount) == static_cast<int>(kEquationCount));
constexpr int kSize = kUnknownCount;

template <class T>
using StateVector = Eigen::Matrix<T, kSize, 1>;
using State = StateVector<double>;

}  // namespace steadyturn::equilibrium
