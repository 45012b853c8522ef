#include "solver/point_steps.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "equilibrium/tyre_law_derivatives.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::Jacobian;
using equilibrium::State;

// Tyre reach (MODEL.md §6 "beyond the tyre's reach"): the largest |F_y|
// along λ ∈ [0, 90°) in the sense needed, sampled at this many slip angles.
constexpr int kReachSamples = 90;

// The slip sweep of saturation_bound: every this many radians of slip from 0
// to kSweepEnd_rad, then a golden-section search around the best sample.
constexpr double kSweepStep_rad = 0.5 * std::numbers::pi / 180.0;
constexpr double kSweepEnd_rad = 30.0 * std::numbers::pi / 180.0;
constexpr int kGoldenSteps = 30;
constexpr double kSweepPastBest_rad = 5.0 * std::numbers::pi / 180.0;

// The largest lateral force the tyre can give at this camber and load in the
// sense of `needed_N`.
double lateral_reach_N(const tyre::Tyre& t, double camber_rad, double load_N, double needed_N) {
    double best = 0.0;
    const double sense = needed_N >= 0.0 ? 1.0 : -1.0;
    for (int k = 0; k < kReachSamples; ++k) {
        const double slip = sense * (std::numbers::pi / 2.0) * k / kReachSamples;
        best = std::max(best, sense * tyre::tyre_forces(t, slip, camber_rad, load_N, 0.0).Fy_N);
    }
    return best;
}

}  // namespace

bool all_rigid(const vehicle::Vehicle& v) {
    return v.rear_wheel.tyre.kind == tyre::TyreModelKind::rigid &&
           v.front_wheel.tyre.kind == tyre::TyreModelKind::rigid;
}

const State& evaluate_recorded(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
                               equilibrium::TyreLaws laws, LastEvaluation& last) {
    last.valid = false;  // not until the evaluation is done
    last.residual = equilibrium::residual(v, c, x, laws, last.dynamics);
    std::memcpy(last.x.data(), x.data(), sizeof(double) * equilibrium::kSize);
    last.valid = true;
    return last.residual;
}

NewtonSummary run_newton(const vehicle::Vehicle& v, const vehicle::Configuration& c, State& x,
                         equilibrium::TyreLaws laws, const QuasiNewtonOptions& options, Jacobian& inverse,
                         LastEvaluation* last, const LastEvaluation* start) {
    const bool reuse_start = start != nullptr && laws == equilibrium::TyreLaws::vehicle && start->matches(x);
    bool first = true;
    auto evaluate = [&](const State& xt, State& r, Jacobian* J) {
        const bool at_start = std::exchange(first, false) && reuse_start && J == nullptr;
        if (J != nullptr) {
            equilibrium::linearise(v, c, xt, laws, r, *J);
        } else if (at_start) {
            r = start->residual;
            if (last != nullptr) *last = *start;
        } else if (last != nullptr) {
            r = evaluate_recorded(v, c, xt, laws, *last);
        } else {
            r = equilibrium::residual(v, c, xt, laws);
        }
    };
    return quasi_newton_solve<equilibrium::kSize>(evaluate, x, options, inverse);
}

std::optional<State> rigid_solve(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                                 const QuasiNewtonOptions& options, int& evaluations) {
    State x = State::Zero();
    Jacobian inverse = Jacobian::Constant(kNaN);
    const NewtonSummary s = run_newton(v, c, x, equilibrium::TyreLaws::rigid, options, inverse);
    evaluations += s.residual_evaluations;
    if (s.status != NewtonStatus::converged) return std::nullopt;
    return x;
}

NoTurnReason classify(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
                      const equilibrium::Dynamics<double>& d) {
    using namespace equilibrium;
    if (!(x[kOmegaSquared] > 0.0)) return NoTurnReason::omega_squared_nonpositive;
    if (!(x[kLoadRear] > 0.0)) return NoTurnReason::wheel_lift_rear;
    if (!(x[kLoadFront] > 0.0)) return NoTurnReason::wheel_lift_front;
    if (!(d.wheels[kFront].contact_speed_unit > 0.0)) return NoTurnReason::front_wheel_moving_backwards;
    // Saturation: the tyre law can no longer rise at the solution,
    // ∂F_tyre/∂λ ≤ 0 or ∂S_tyre/∂κ ≤ 0.
    const std::array<const tyre::Tyre*, 2> tyres{&v.rear_wheel.tyre, &v.front_wheel.tyre};
    const std::array<double, 2> camber{c.rear.camber_rad, c.front.camber_rad};
    const std::array<NoTurnReason, 2> saturated{NoTurnReason::tyre_saturated_rear,
                                                NoTurnReason::tyre_saturated_front};
    for (int i = 0; i < 2; ++i) {
        if (tyres[i]->kind == tyre::TyreModelKind::rigid) continue;
        const WheelUnknowns& u = kWheelUnknowns[i];
        // tyre_law_slopes: the two components of tyre_law_derivatives this
        // test reads, bit for bit, without differentiating M_z.
        const TyreLawSlopes law = tyre_law_slopes(*tyres[i], x[u.slip], camber[i], x[u.load], x[u.kappa]);
        if (law.dFy_dslip <= 0.0 || law.dFx_dkappa <= 0.0) return saturated[i];
    }
    return NoTurnReason::none;
}

NoTurnReason reach_bound(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& rigid) {
    using namespace equilibrium;
    const std::array<const vehicle::Wheel*, 2> wheel{&v.rear_wheel, &v.front_wheel};
    const std::array<const vehicle::WheelPose*, 2> pose{&c.rear, &c.front};
    const std::array<NoTurnReason, 2> saturated{NoTurnReason::tyre_saturated_rear,
                                                NoTurnReason::tyre_saturated_front};
    for (int i = 0; i < 2; ++i) {
        if (wheel[i]->tyre.kind == tyre::TyreModelKind::rigid) continue;
        const WheelUnknowns& u = kWheelUnknowns[i];
        const double needed = rigid[u.lateral];
        const double n = rigid[u.load];
        if (n > 0.0 && std::abs(needed) > lateral_reach_N(wheel[i]->tyre, pose[i]->camber_rad, n, needed)) {
            return saturated[i];
        }
    }
    return NoTurnReason::none;
}

std::optional<double> grip_margin_N(const vehicle::Vehicle& v, const vehicle::Configuration& c, int wheel,
                                    double slip_rad, State& x, const QuasiNewtonOptions& options, int& evaluations) {
    using namespace equilibrium;
    const WheelUnknowns& u = kWheelUnknowns[wheel];
    const int law = wheel == kRear ? kLawLateralRear : kLawLateralFront;
    // The residual with that wheel's lateral law replaced by λ − λ_given
    // (unscaled, as the rigid laws of MODEL.md §6).
    auto evaluate = [&](const State& xt, State& r, Jacobian* J) {
        if (J != nullptr) {
            linearise(v, c, xt, TyreLaws::vehicle, r, *J);
            J->row(law).setZero();
            (*J)(law, u.slip) = 1.0;
        } else {
            r = residual(v, c, xt);
        }
        r[law] = xt[u.slip] - slip_rad;
    };
    x[u.slip] = slip_rad;
    Jacobian inverse = Jacobian::Constant(kNaN);
    const NewtonSummary s = quasi_newton_solve<kSize>(evaluate, x, options, inverse);
    evaluations += s.residual_evaluations;
    if (s.status != NewtonStatus::converged || !(x[u.load] > 0.0)) return std::nullopt;
    const tyre::Tyre& t = wheel == kRear ? v.rear_wheel.tyre : v.front_wheel.tyre;
    const double camber = wheel == kRear ? c.rear.camber_rad : c.front.camber_rad;
    const double given = tyre::tyre_forces(t, slip_rad, camber, x[u.load], x[u.kappa]).Fy_N;
    const double sense = x[u.lateral] >= 0.0 ? 1.0 : -1.0;
    return sense * (given - x[u.lateral]);
}

NoTurnReason saturation_bound(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& rigid,
                              const QuasiNewtonOptions& options, int& evaluations) {
    using namespace equilibrium;
    const std::array<const vehicle::Wheel*, 2> wheel{&v.rear_wheel, &v.front_wheel};
    const std::array<NoTurnReason, 2> saturated{NoTurnReason::tyre_saturated_rear,
                                                NoTurnReason::tyre_saturated_front};
    for (int i = 0; i < 2; ++i) {
        if (wheel[i]->tyre.kind == tyre::TyreModelKind::rigid) continue;
        const double sense = rigid[kWheelUnknowns[i].lateral] >= 0.0 ? 1.0 : -1.0;
        State x = rigid, at_best = rigid;
        double best = -std::numeric_limits<double>::infinity(), best_slip = 0.0, swept_to = -1.0;
        for (double slip = 0.0; slip <= kSweepEnd_rad; slip += kSweepStep_rad) {
            const std::optional<double> margin = grip_margin_N(v, c, i, sense * slip, x, options, evaluations);
            if (!margin) break;
            swept_to = slip;
            if (*margin > best) at_best = x;
            if (*margin > best) {
                best = *margin;
                best_slip = slip;
            }
        }
        // The sweep may end early where the reduced equilibrium is not found
        // (large slip); it must have gone well past its best sample.
        if (swept_to < best_slip + kSweepPastBest_rad || best >= 0.0) continue;
        // Golden-section search for the largest margin near the best sample.
        double a = std::max(0.0, best_slip - kSweepStep_rad), b = best_slip + kSweepStep_rad;
        const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
        bool refined = true;
        x = at_best;
        for (int k = 0; k < kGoldenSteps && refined; ++k) {
            const double m1 = b - ratio * (b - a), m2 = a + ratio * (b - a);
            const std::optional<double> f1 = grip_margin_N(v, c, i, sense * m1, x, options, evaluations);
            const std::optional<double> f2 = grip_margin_N(v, c, i, sense * m2, x, options, evaluations);
            if (!f1 || !f2) {
                refined = false;
                break;
            }
            best = std::max({best, *f1, *f2});
            (*f1 > *f2 ? b : a) = *f1 > *f2 ? m2 : m1;
        }
        if (refined && best < 0.0) return saturated[i];
    }
    return NoTurnReason::none;
}

}  // namespace steadyturn::solver
