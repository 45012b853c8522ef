#pragma once
// Eigen-analysis of a relative equilibrium (MODEL.md §12): the exact
// Jacobian A, its eigenvalues and eigenvectors, mode shapes and names, and
// the following of names along a sweep by eigenvector continuity.
//
// Naming rules (docs/stability.md), applied to one spectrum:
//  - neutral: where the held inputs leave a family of relative equilibria
//    (lossless vehicle on rigid tyres; lossless straight running), the real
//    eigenvalue whose eigenvector is closest to the null vector of A, the
//    family's tangent. Never by a threshold on |s|. Its partner near the
//    capsize zero crossing is then taken from trace A (MODEL.md §12).
//  - weave: the oscillatory pair of lowest frequency among those led by roll
//    and not mostly lagged slip (q = |δ̂/φ̂| is small for it, but on
//    slipping tyres not always the smallest).
//  - wobble: of the other oscillatory pairs with q > kSteerDominated, the one
//    of largest q.
//  - castor: of the real modes with q > kSteerDominated, the one of largest q.
//  - speed: the real mode whose shape is carried by the rear contact's
//    forward speed and the wheel spins rather than by roll, steer and yaw.
//  - capsize: the slowest remaining real mode.
//  Everything else is `oscillatory` or `real`.

#include <complex>
#include <string>
#include <vector>

#include "dynamics/state_derivative.hpp"

namespace steadyturn::dynamics {

// q above this: a steer-dominated mode (castor, wobble). The benchmark's
// weave has q = 1.3–4.2 and its castor q = 10–1600 (MODEL.md §12).
inline constexpr double kSteerDominated = 6.0;

// A state-sized complex vector, held in place (no heap: a map point's
// spectrum makes one per eigenvalue).
using ComplexStateVector = Eigen::Matrix<std::complex<double>, Eigen::Dynamic, 1, 0, kMaxStateSize, 1>;

struct Mode {
    std::complex<double> eigenvalue;
    std::string name;
    double frequency_Hz = 0.0;       // |Im s| / 2π
    double damping_ratio = 0.0;      // −Re s / |s|
    double time_to_half_or_double_s = 0.0;  // ln 2 / |Re s|; infinite for Re s = 0
    double steer_roll_ratio = 0.0;   // q = |δ̂/φ̂|
    // Participations |φ̂|, |δ̂|, |ψ̂| = |r̂/s|, |v̂/(s p)|, the largest 1.
    double roll = 0.0, steer = 0.0, yaw = 0.0, lateral = 0.0;
    ComplexStateVector shape;        // eigenvector in scaled state units, unit norm
};

struct Spectrum {
    std::vector<Mode> modes;   // both members of each pair, sorted by decreasing Re s
    bool stable = false;       // every Re s < 0, neutral left out
    double largest_real = 0.0; // max Re s, neutral left out
    double trace = 0.0;
};

// `guess` (optional) starts the load solve (a steady turn's own loads).
// The spectrum at state x of model m; empty modes when the dynamics cannot
// be evaluated there.
Spectrum spectrum(const Model& m, const StateVector& x, const LoadGuess* guess = nullptr);

// Names carried from `previous` (a neighbour on a sweep) by eigenvector
// continuity instead of the rules: each mode takes the name of the previous
// mode whose shape it matches best, one to one as far as the counts allow.
void carry_names(const Spectrum& previous, Spectrum& current);

// Whether carry_names' matching of `current` to `previous` is clear: every
// named mode matched with a similarity |⟨ŝ_prev, ŝ⟩| of at least
// kClearMatch. At 45° roll on the default bike the weave's best match from
// 5 m/s is 0.63 at 6 m/s (the next candidates 0.53 and 0.49: a guess), 0.80
// at 5.5 and 0.94 at 5.25 m/s (the next 0.54); modes that are about to
// merge (capsize and a tyre-lag root near 5.2 m/s) match 0.998 and 0.94, so
// no margin between candidates is asked for (it would subdivide there for
// nothing). A sweep whose step is not clear is subdivided
// (solver/stability.hpp root_locus).
inline constexpr double kClearMatch = 0.9;
bool clear_match(const Spectrum& previous, const Spectrum& current);

// The mode of a name (the member with Im s ≥ 0 of a pair), or nullptr.
const Mode* find_mode(const Spectrum& s, std::string_view name);

// What a map reports of a spectrum (NaN where a mode is absent).
struct ModeSummary {
    double weave_frequency_Hz, weave_damping_ratio;
    double wobble_frequency_Hz, wobble_damping_ratio;
    double capsize_rate_per_s;    // Re s of capsize: > 0 diverges
    double largest_real_per_s;    // neutral left out
    bool stable;
};
ModeSummary summarise(const Spectrum& s);

}  // namespace steadyturn::dynamics
