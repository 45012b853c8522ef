#include "solver/speed_newton.hpp"

#include <optional>

#include <unsupported/Eigen/AutoDiff>

#include "equilibrium/residual.hpp"
#include "equilibrium/turn_centre.hpp"
#include "vehicle/configuration.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::kSize;
using equilibrium::State;

constexpr int kSteer = kSize;  // δ's place in z
constexpr double kChordContraction = 0.3;

// V and its derivatives in (Ω², λ_r, λ_f), the unknowns it depends on.
using SpeedDual = Eigen::AutoDiffScalar<Eigen::Vector3d>;

double speed_at(const vehicle::Configuration& c, const State& x) {
    using namespace equilibrium;
    const TurnCentre<double> centre = turn_centre(c, x[kSlipRear], x[kSlipFront]);
    if (!centre.exists) return kNaN;
    return rear_contact_speed(c, x[kOmegaSquared], centre);
}

}  // namespace

SpeedNewtonResult solve_speed_newton(const vehicle::Vehicle& v, double roll_rad, double speed_mps,
                                     const ArcVector& start, double pitch_guess_rad, const ArcOptions& options,
                                     ArcMatrix& inverse) {
    using namespace equilibrium;
    SpeedNewtonResult out;
    double pitch = pitch_guess_rad;  // the last pitch root, the next one's guess
    int linearisations = 0;
    // The configuration of the last evaluation (at its δ, c->steer_rad).
    std::optional<vehicle::Configuration> c;
    auto evaluate = [&](const ArcVector& z, ArcVector& F, ArcMatrix* J) {
        F.setConstant(kNaN);
        const double steer = z[kSteer];
        const State x = z.head<kSize>();
        c = vehicle::configure(v, roll_rad, steer, pitch);
        if (!c) return;
        pitch = c->pitch_rad;
        if (J == nullptr) {
            F.head<kSize>() = residual(v, *c, x);
            F[kSteer] = speed_at(*c, x) / speed_mps - 1.0;
            return;
        }
        ++linearisations;
        const double h = options.steer_difference_rad;
        const std::optional<vehicle::Configuration> c_shifted = vehicle::configure(v, roll_rad, steer + h, pitch);
        if (!c_shifted) return;
        State r;
        Jacobian Jx;
        linearise(v, *c, x, TyreLaws::vehicle, r, Jx);
        const State r_shifted = residual(v, *c_shifted, x);
        const SpeedDual omega_squared(x[kOmegaSquared], 3, 0);
        const SpeedDual slip_rear(x[kSlipRear], 3, 1);
        const SpeedDual slip_front(x[kSlipFront], 3, 2);
        const TurnCentre<SpeedDual> centre = turn_centre(*c, slip_rear, slip_front);
        if (!centre.exists) return;
        const SpeedDual speed = rear_contact_speed(*c, omega_squared, centre);
        const double speed_shifted = speed_at(*c_shifted, x);
        J->topLeftCorner<kSize, kSize>() = Jx;
        J->topRightCorner<kSize, 1>() = (r_shifted - r) / h;
        J->bottomRows<1>().setZero();
        (*J)(kSteer, kOmegaSquared) = speed.derivatives()[0] / speed_mps;
        (*J)(kSteer, kSlipRear) = speed.derivatives()[1] / speed_mps;
        (*J)(kSteer, kSlipFront) = speed.derivatives()[2] / speed_mps;
        (*J)(kSteer, kSteer) = (speed_shifted - speed.value()) / (h * speed_mps);
        F.head<kSize>() = r;
        F[kSteer] = speed.value() / speed_mps - 1.0;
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
    out.residual_evaluations = s.residual_evaluations + linearisations;
    return out;
}

}  // namespace steadyturn::solver
