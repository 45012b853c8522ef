#pragma once
// Stability of steady turns (MODEL.md §12, docs/stability.md): a steady turn
// found by the point solver or by trim, its relative equilibrium, the check
// that the dynamic equations hold it, and its named modes. A root locus is a
// sequence of trims at one roll and rising speed whose mode names are carried
// from the first point by eigenvector continuity.

#include <string>
#include <vector>

#include "dynamics/modes.hpp"
#include "dynamics/relative_equilibrium.hpp"
#include "solver/point_result.hpp"
#include "solver/trim.hpp"

namespace steadyturn::solver {

struct StabilityPoint {
    // "solved" (a steady turn), "straight_running" (φ = δ = 0 at a speed),
    // else the point's or the trim's status, with `reason`: no spectrum then.
    std::string status;
    std::string reason;
    PointResult point;   // the turn (for straight running: roll, steer, speed, torques)
    dynamics::Control control = dynamics::Control::free;
    double check_relative_equilibrium = kNaN;
    dynamics::Spectrum spectrum;
    bool has_spectrum() const { return !spectrum.modes.empty(); }
};

// At a roll and steer (φ = δ = 0 is not a turn: status straight_running
// without a spectrum, since no speed is given).
StabilityPoint stability_at_point(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                                  dynamics::Control control);

// At a trim target; a target with roll 0 and a speed is straight running.
StabilityPoint stability_at_trim(const vehicle::Vehicle& v, const TrimTarget& target, dynamics::Control control);

// Straight running at a speed (MODEL.md §12).
StabilityPoint stability_straight(const vehicle::Vehicle& v, double speed_mps, dynamics::Control control);

// The root locus at fixed roll (0: straight running) over `speeds_mps`; the
// names of the first point with a spectrum are carried to the next by
// eigenvector continuity (dynamics::carry_names); a mode that continuity
// leaves generic takes the rules' name at a point only when no mode holds
// that name there.
std::vector<StabilityPoint> root_locus(const vehicle::Vehicle& v, double roll_rad,
                                       const std::vector<double>& speeds_mps, dynamics::Control control);

// The spectrum of every solved point of a map (empty for the others), on
// `threads` threads (0: one per core); the order of `points`.
std::vector<dynamics::Spectrum> map_spectra(const vehicle::Vehicle& v, const std::vector<PointResult>& points,
                                            dynamics::Control control, unsigned threads);

}  // namespace steadyturn::solver
