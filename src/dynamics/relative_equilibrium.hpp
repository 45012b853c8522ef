#pragma once
// The relative equilibrium of the dynamic model that a solved steady turn is
// (MODEL.md §12), built from the point's reported quantities, and the check
// that the dynamic equations hold it: ẋ, made dimensionless, must vanish.

#include <numbers>
#include <optional>

#include "dynamics/state_derivative.hpp"
#include "dynamics/unknowns_lu.hpp"
#include "solver/point_result.hpp"

namespace steadyturn::dynamics {

// The state and the model (inputs held at the point's τ, T_d; locked steer
// at its δ) of a solved point.
struct RelativeEquilibrium {
    Model model;
    StateVector state;
    double speed_mps = 0.0;  // of the rear contact, for reports
};

// Throws std::invalid_argument for an unsolved point, or as make_model().
RelativeEquilibrium relative_equilibrium(const vehicle::Vehicle& v, const solver::PointResult& p, Control control);

// Straight running at speed V (MODEL.md §12): φ = δ = 0, every frame point
// moving at V c_r, N, S, κ and T_d from the in-plane balance with drag, lift
// and rolling resistance; τ = 0 (a left/right symmetric vehicle). Throws
// std::invalid_argument for V < 0, or V = 0 with a slipping tyre.
RelativeEquilibrium straight_running(const vehicle::Vehicle& v, double speed_mps, Control control);

// 2-norm of ẋ at the equilibrium made dimensionless (MODEL.md §12): angular
// accelerations × p/g, linear ones / g, spin accelerations × r/g, λ′ rates
// × σ/|u_c|, and the angle rates φ̇, δ̇ × √(p/g). NaN when the dynamics
// cannot be evaluated there.
double equilibrium_check(const Model& m, const StateVector& x, const LoadGuess* guess = nullptr);

// The factorised load Jacobian of one check, carried to the next points of
// a map row as the chord of their load solves (MODEL.md §12 "Loads"): it
// saves forming and factorising the 15 × 15 Jacobian, about 40 % of a
// check. The chord converges to the same loads, hence the same ẋ, while it
// contracts; it is used only within `steer_span_rad` of steer and a factor
// exp(±log_speed_span) of speed of the point it was formed at, at the same
// roll and rider side, where its contraction ρ(I − C⁻¹J) measured ≤ 0.014
// on the default bike at 10–50° of roll (docs/stability.md). At an equilibrium
// the check is round-off, J⁻¹ r with r ~ 1e-16: the chord changes it by
// that fraction ρ of itself. One vehicle per chord.
class CheckChord {
public:
    static constexpr double kDefaultSteerSpan_rad = 0.5 * std::numbers::pi / 180.0;
    static constexpr double kDefaultLogSpeedSpan = 0.1;
    explicit CheckChord(double steer_span_rad = kDefaultSteerSpan_rad,
                        double log_speed_span = kDefaultLogSpeedSpan)
        : steer_span_rad_(steer_span_rad), log_speed_span_(log_speed_span) {}

    // Whether the chord may start the check of p.
    bool covers(const solver::PointResult& p) const;
    void keep(const UnknownsLU& lu, const solver::PointResult& p);
    const UnknownsLU& lu() const { return lu_; }
    // How many Jacobians were formed and kept (for the tests).
    int fresh_jacobians() const { return fresh_jacobians_; }

private:
    int fresh_jacobians_ = 0;
    double steer_span_rad_, log_speed_span_;
    bool valid_ = false;
    UnknownsLU lu_;
    double roll_rad_ = 0.0, steer_rad_ = 0.0, log_speed_ = 0.0, rider_inside_ = 0.0;
};

// The check of a solved point in free control, the one `point` and `map`
// report with the §9 checks. A Magic Formula tyre without relaxation
// coefficients is checked without lag (at an equilibrium σ does not enter).
// `chord` (optional, in and out): a map row's CheckChord. The pose is §3's
// configuration of the turn (MODEL.md §12 lets the dynamics share it):
// `configuration` when the caller has it (the one p was solved in), else
// formed from p's roll, steer and pitch, which gives the same one bit for
// bit (its pitch search stops at once at p's pitch root).
double relative_equilibrium_check(const vehicle::Vehicle& v, const solver::PointResult& p,
                                  CheckChord* chord = nullptr, const vehicle::Configuration* configuration = nullptr);

}  // namespace steadyturn::dynamics
