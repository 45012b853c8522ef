#pragma once
// The state derivative ẋ = f(x) of the dynamic model of MODEL.md §12 at any
// state (not only steady ones), and its exact Jacobian A = ∂f/∂x.
//
// Each evaluation solves the 15 equations of dynamics/equations_of_motion.hpp
// for the speed rates and the loads N_r, N_f, S, F: Newton's method with the
// Jacobian of unknowns_jacobian.hpp factorised by unknowns_lu.hpp (one step
// when every load enters linearly, a few for the Magic Formula). A: through
// that solve, the pitch root and the dependent speeds by implicit functions.

#include <array>
#include <optional>

#include "dynamics/state.hpp"
#include "dynamics/equations_of_motion.hpp"

namespace steadyturn::dynamics {

// The model for a vehicle, control and held inputs; throws
// std::invalid_argument for a Magic Formula tyre without relaxation
// coefficients (MODEL.md §12: no lag, no dynamics). `rider_inside` is the
// side the rider's pose leans to (MODEL.md §11: that of the steady turn,
// PointResult::rider_inside; 0 for straight running, no pose).
Model make_model(const vehicle::Vehicle& v, Control control, double steer_torque_Nm, double drive_torque_Nm,
                 double locked_steer_rad = 0.0, double rider_inside = 0.0);

// The same without that refusal (such a tyre then has no lag state): for
// the relative-equilibrium check, where σ does not enter.
Model make_model_unchecked(const vehicle::Vehicle& v, Control control, double steer_torque_Nm,
                           double drive_torque_Nm, double locked_steer_rad = 0.0, double rider_inside = 0.0);

// One evaluation in detail (double), for the checks and tests.
struct Evaluation {
    StateVector state_rate;          // ẋ
    Eigen::Matrix<double, kSpeedCount, 1> speeds;       // all nine, dependent ones solved
    Eigen::Matrix<double, kSpeedCount, 1> speed_rates;  // their rates
    double pitch_rad = 0.0;
    std::array<double, 2> load_N{}, longitudinal_N{}, lateral_N{};
    std::array<double, 2> slip_rad{}, kappa{}, contact_speed_mps{}, relaxation_length_m{};
    Eigen::Vector3d rear_centre_velocity_mps, rear_centre_acceleration_mps2;
    // dE/dt of E = KE + PE − τ δ, term by term: m v·a and ω·Ḣ of each body,
    // −m g v_z of each body, −τ δ̇ (MODEL.md §12 energy anchor).
    std::array<double, 13> energy_rate_terms{};
    int newton_iterations = 0;
};

// A start for the load solve (e.g. a steady turn's own loads), rear then front.
struct LoadGuess {
    std::array<double, 2> load_N{}, longitudinal_N{}, lateral_N{};
};

// Empty when the configuration has no pitch root or the load solve fails.
std::optional<Evaluation> evaluate(const Model& m, const StateVector& x, const LoadGuess* guess = nullptr);

// ẋ alone, with the contact speeds and relaxation lengths that scale its lag
// rows: the same numbers as evaluate() gives, without the energy terms and
// the rest of its detail (the relative-equilibrium check of every point).
struct StateRate {
    StateVector state_rate;
    std::array<double, 2> contact_speed_mps{}, relaxation_length_m{};
};
std::optional<StateRate> state_rate(const Model& m, const StateVector& x, const LoadGuess* guess = nullptr);

// ∂(all nine speeds)/∂x: how the dependent speeds (for rigid tyres u, v, r,
// ω_s,f; always μ̇) follow a perturbation of the state.
using SpeedJacobian = Eigen::Matrix<double, kSpeedCount, Eigen::Dynamic, 0, kSpeedCount, kMaxStateSize>;

// ẋ and A = ∂ẋ/∂x at x; false when evaluate() would be empty.
// Two passes (dynamics/linearise.cpp): the coordinates φ, δ, on which the
// pose and the partial velocities depend, with everything 2-wide; the
// other states with the pose and partials as plain doubles.
// `guess` (optional) starts the load solve, as for evaluate().
bool linearise(const Model& m, const StateVector& x, StateVector& rate, SystemMatrix& A,
               SpeedJacobian* speeds = nullptr, const LoadGuess* guess = nullptr);

}  // namespace steadyturn::dynamics
