#include "solver/speed_newton.hpp"

#include <optional>

#include "equilibrium/residual.hpp"
#include "equilibrium/speed_gradient.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::kSize;
using equilibrium::State;

constexpr int kSteer = kSize;  // δ's place in z
constexpr double kChordContraction = 0.3;

}  // namespace

SpeedNewtonResult solve_speed_newton(const vehicle::Vehicle& v, const vehicle::RollGeometry& roll, double speed_mps,
                                     const ArcVector& start, double pitch_guess_rad, const ArcOptions& options,
                                     ArcMatrix& inverse) {
    using namespace equilibrium;
    SpeedNewtonResult out;
    double pitch = pitch_guess_rad;  // the last pitch root, the next one's guess
    int linearisations = 0;
    // The configuration of the last evaluation (at its δ, c->steer_rad).
    std::optional<vehicle::Configuration> c;
    LastEvaluation& last = out.evaluation;
    auto evaluate = [&](const ArcVector& z, ArcVector& F, ArcMatrix* J) {
        F.setConstant(kNaN);
        last.valid = false;
        const double steer = z[kSteer];
        const State x = z.head<kSize>();
        c = vehicle::configure(v, roll, steer, pitch);
        if (!c) return;
        pitch = c->pitch_rad;
        if (J == nullptr) {
            F.head<kSize>() = evaluate_recorded(v, *c, x, TyreLaws::vehicle, last);
            const std::optional<double> speed = rear_speed(*c, x, last.dynamics);
            F[kSteer] = (speed ? *speed : kNaN) / speed_mps - 1.0;
            return;
        }
        ++linearisations;
        const double h = options.steer_difference_rad;
        const std::optional<vehicle::Configuration> c_shifted = vehicle::configure(v, roll, steer + h, pitch);
        if (!c_shifted) return;
        State r;
        Jacobian Jx;
        linearise(v, *c, x, TyreLaws::vehicle, r, Jx);
        const State r_shifted = residual(v, *c_shifted, x);
        const std::optional<SpeedGradient> speed = speed_gradient(*c, *c_shifted, h, x);
        if (!speed) return;
        J->topLeftCorner<kSize, kSize>() = Jx;
        J->topRightCorner<kSize, 1>() = (r_shifted - r) / h;
        J->bottomRows<1>() = speed->gradient.transpose() / speed_mps;
        F.head<kSize>() = r;
        F[kSteer] = speed->speed_mps / speed_mps - 1.0;
    };
    out.z = start;
    // A linearisation here costs about ten residuals (11 dual directions, a
    // second configuration for the δ difference): chord steps are kept while
    // each shrinks ‖F‖ threefold.
    QuasiNewtonOptions newton = options.newton;
    newton.chord_contraction = kChordContraction;
    const NewtonSummary s = quasi_newton_solve<kArcSize>(evaluate, out.z, newton, inverse);
    out.converged = s.status == NewtonStatus::converged;
    // The root is the last point evaluated (quasi_newton_solve accepts a
    // step only after evaluating it; a relinearisation at the root uses
    // its δ again).
    if (out.converged && c && c->steer_rad == out.z[kSteer]) out.configuration = c;
    if (!out.configuration || !last.matches(out.z.head<kSize>())) last.valid = false;
    out.residual_evaluations = s.residual_evaluations + linearisations;
    return out;
}

}  // namespace steadyturn::solver
