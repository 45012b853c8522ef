#include "solver/principal_arc.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "equilibrium/tyre_law_derivatives.hpp"

#include "equilibrium/dynamics.hpp"
#include "equilibrium/speed_gradient.hpp"
#include "equilibrium/turn_centre.hpp"
#include "solver/point_steps.hpp"

namespace steadyturn::solver {
namespace {

using equilibrium::Jacobian;
using equilibrium::kSize;
using equilibrium::State;

constexpr int kSteer = kSize;  // δ's place in y

// θ of the first crossing inside a segment: Newton's method on the Hermite
// cubic's δ(θ) from the secant's θ, kept inside the bracket (a bisection
// where a step would leave it), until a step is below this. It replaced 20
// bisections (θ to 1e-6) whose unpredictable branches cost 2.5 % of a
// roll × steer map's CPU time; the point is then solved at exactly δ, so
// θ's last digits change nothing.
constexpr double kCrossingTolerance = 1e-12;
constexpr int kCrossingIterations = 30;
// A segment that holds a fold is searched at this many θ for its first
// sample past the requested δ before the bisection.
constexpr int kFoldSamples = 32;

// The cubic Hermite basis on a segment of the given length at θ: the weights
// of y_a, t_a, y_b, t_b.
std::array<double, 4> hermite_weights(double theta, double length) {
    const double t2 = theta * theta, t3 = t2 * theta;
    return {2.0 * t3 - 3.0 * t2 + 1.0, (t3 - 2.0 * t2 + theta) * length, -2.0 * t3 + 3.0 * t2, (t3 - t2) * length};
}

// Their derivatives in θ.
std::array<double, 4> hermite_weight_slopes(double theta, double length) {
    const double t2 = theta * theta;
    return {6.0 * t2 - 6.0 * theta, (3.0 * t2 - 4.0 * theta + 1.0) * length, -6.0 * t2 + 6.0 * theta,
            (3.0 * t2 - 2.0 * theta) * length};
}

// The δ component of a segment's Hermite combination with weights w of
// y_a, t_a, y_b, t_b (hermite_weights: δ; hermite_weight_slopes: dδ/dθ).
double steer_with(const std::array<double, 4>& w, const ArcNode& a, const ArcNode& b) {
    return w[0] * a.y[kSteer] + w[1] * a.tangent[kSteer] + w[2] * b.y[kSteer] + w[3] * b.tangent[kSteer];
}

}  // namespace

PrincipalArc::PrincipalArc(const vehicle::Vehicle& v, double roll_rad, const ArcOptions& options)
    : v_(v),
      roll_rad_(roll_rad),
      geometry_(v, roll_rad),
      sense_(roll_rad >= 0.0 ? 1.0 : -1.0),
      options_(options),
      step_up_(options.first_step),
      step_down_(options.first_step) {
    using namespace equilibrium;
    // Scales of y: each unknown over a typical size, so that one arclength
    // unit is comparable in every direction (MODEL.md §6's residual scales).
    const double weight_N = residual_scales(v).force_N;
    scale_.setOnes();
    scale_[kOmegaSquared] = v.gravity_mps2 / v.wheelbase_m;
    for (const int k : {kLoadRear, kLoadFront, kLateralRear, kLateralFront, kLongitudinalRear, kLongitudinalFront}) {
        scale_[k] = weight_N;
    }
    y_scale_ << scale_, 1.0;
    if (!seed()) {
        low_end_ = high_end_ = empty_end();
    }
}

ArcEnd PrincipalArc::empty_end() {
    // No steer of the roll has an admissible seed: the evidence is the bound
    // of MODEL.md §6 at the first seed steer, for the whole roll.
    ArcEnd end;
    end.reached = true;
    const std::optional<vehicle::Configuration> c = configuration(sense_ * options_.seed_steer_rad.front(), 0.0);
    if (!c) {
        end.reason = NoTurnReason::no_pitch_root;
        return end;
    }
    const std::optional<State> rigid = rigid_solve(v_, *c, options_.newton, seed_evaluations_);
    if (rigid) {
        // The grip margin with every other equation satisfied first; the
        // cruder reach at the rigid solve's forces only without it.
        end.reason = saturation_bound(v_, *c, *rigid, options_.newton, seed_evaluations_);
        if (end.reason == NoTurnReason::none) end.reason = reach_bound(v_, *c, *rigid);
    }
    if (end.reason == NoTurnReason::none) end.status = PointStatus::not_converged;
    return end;
}

std::optional<vehicle::Configuration> PrincipalArc::configuration(double steer_rad, double pitch_guess_rad) const {
    return vehicle::configure(v_, geometry_, steer_rad, pitch_guess_rad);
}

State PrincipalArc::unknowns(const ArcVector& y) const { return y.head<kSize>().cwiseProduct(scale_); }

bool PrincipalArc::seed() {
    for (const double s : options_.seed_steer_rad) {
        const double steer = sense_ * s;
        const std::optional<vehicle::Configuration> c = configuration(steer, 0.0);
        if (!c) continue;
        const std::optional<State> rigid = rigid_solve(v_, *c, options_.newton, seed_evaluations_);
        if (!rigid) continue;
        State x = *rigid;
        Jacobian inverse = Jacobian::Constant(kNaN);
        LastEvaluation last;
        const NewtonSummary s_newton =
            run_newton(v_, *c, x, equilibrium::TyreLaws::vehicle, options_.newton, inverse, &last);
        seed_evaluations_ += s_newton.residual_evaluations;
        if (s_newton.status != NewtonStatus::converged) continue;
        const equilibrium::Dynamics<double> d =
            last.matches(x) ? last.dynamics : equilibrium::evaluate_dynamics(v_, *c, x, false);
        if (classify(v_, *c, x, d) != NoTurnReason::none) continue;
        ArcNode n;
        n.x = x;
        n.steer_rad = steer;
        n.pitch_rad = c->pitch_rad;
        n.speed_mps = equilibrium::rear_speed(*c, x, d).value_or(kNaN);
        n.y.head<kSize>() = x.cwiseQuotient(scale_);
        n.y[kSteer] = steer;
        // In arc order δ falls in the roll's sense.
        ArcVector along = ArcVector::Zero();
        along[kSteer] = -sense_;
        if (!finish_node(n, along, seed_evaluations_)) continue;
        down_.push_back(n);
        return true;
    }
    return false;
}

std::optional<ArcMatrix> PrincipalArc::augmented(const State& x, double steer_rad, double pitch_rad,
                                                  int& evaluations, ArcVector* speed_out) const {
    const std::optional<vehicle::Configuration> c = configuration(steer_rad, pitch_rad);
    const std::optional<vehicle::Configuration> c_shifted =
        configuration(steer_rad + options_.steer_difference_rad, pitch_rad);
    if (!c || !c_shifted) return std::nullopt;
    State r;
    Jacobian J;
    equilibrium::linearise(v_, *c, x, equilibrium::TyreLaws::vehicle, r, J);
    const State r_shifted = equilibrium::residual(v_, *c_shifted, x);
    evaluations += 2;
    ArcMatrix A;
    A.topLeftCorner<kSize, kSize>() = J * scale_.asDiagonal();
    A.topRightCorner<kSize, 1>() = (r_shifted - r) / options_.steer_difference_rad;
    A.bottomRows<1>().setZero();
    if (speed_out != nullptr) {
        const auto speed = equilibrium::speed_gradient(*c, *c_shifted, options_.steer_difference_rad, x);
        *speed_out = speed ? speed->gradient : ArcVector::Constant(kNaN);
    }
    return A;
}

bool PrincipalArc::finish_node(ArcNode& n, const ArcVector& previous_tangent, int& evaluations) {
    std::optional<ArcMatrix> A = augmented(n.x, n.steer_rad, n.pitch_rad, evaluations, &n.speed_gradient);
    if (!A) return false;
    // Tangent: A t = e₁₂ with the previous tangent as the last row, so that
    // t·t_previous = 1 > 0 keeps the sense of travel; t is the last column
    // of A⁻¹.
    A->bottomRows<1>() = previous_tangent.transpose();
    const ArcMatrix inverse = A->inverse();
    const ArcVector t = inverse.col(kSteer);
    if (!t.allFinite() || t.norm() == 0.0) return false;
    n.tangent = t.normalized();
    // The corrector's matrix has the node's own tangent as its last row:
    // A + e₁₂ dᵀ with d = t̂ − t_previous, whose inverse is Sherman and
    // Morrison's A⁻¹ − t (dᵀA⁻¹) / (1 + d·t); the denominator is t̂·t = ‖t‖.
    const ArcVector d = n.tangent - previous_tangent;
    n.augmented_inverse = inverse - (t / (1.0 + d.dot(t))) * (d.transpose() * inverse);
    n.unit_speed_inverse = unit_speed_inverse(n);
    return n.augmented_inverse.allFinite();
}

const equilibrium::Jacobian& PrincipalArc::inverse_jacobian(std::size_t i) {
    // node(i)'s own mapping of the index, on this (non-const) arc.
    ArcNode& n = const_cast<ArcNode&>(std::as_const(*this).node(i));
    if (!n.inverse_jacobian.allFinite()) {
        // A = [∂r/∂x·S, ∂r/∂δ; t̂ᵀ]: (∂r/∂x)⁻¹ = S (∂r/∂x·S)⁻¹.
        n.inverse_jacobian = scale_.asDiagonal() * leading_block_inverse(n.augmented_inverse);
    }
    return n.inverse_jacobian;
}

equilibrium::Jacobian leading_block_inverse(const ArcMatrix& inverse) {
    constexpr int n = equilibrium::kSize;
    const double s = inverse(n, n);
    if (s == 0.0) return equilibrium::Jacobian::Constant(kNaN);
    return inverse.topLeftCorner<n, n>() - inverse.topRightCorner<n, 1>() * inverse.bottomLeftCorner<1, n>() / s;
}

ArcMatrix PrincipalArc::speed_inverse(std::size_t i, double speed_mps) const {
    ArcMatrix inverse = node(i).unit_speed_inverse;
    inverse.col(kSteer) *= speed_mps;
    return inverse;
}

ArcMatrix PrincipalArc::unit_speed_inverse(const ArcNode& n) const {
    // With D = diag(S, 1), the node's corrector matrix A = [∂r/∂x·S, ∂r/∂δ; t̂ᵀ]
    // is A″D with A″ = [∂r/∂x, ∂r/∂δ; t̂ᵀD⁻¹], so A″⁻¹ = D A⁻¹; the speed
    // matrix (V* = 1) is A″ + e₁₂ wᵀ with w = ∂V/∂(x, δ) − D⁻¹t̂, whose
    // inverse is A″⁻¹ − (A″⁻¹e₁₂)(wᵀA″⁻¹) / (1 + wᵀA″⁻¹e₁₂).
    const ArcVector& D = y_scale_;
    const ArcMatrix inverse = D.asDiagonal() * n.augmented_inverse;
    const ArcVector w = n.speed_gradient - n.tangent.cwiseQuotient(D);
    const ArcVector column = inverse.col(kSteer);
    const double denominator = 1.0 + w.dot(column);
    if (!std::isfinite(denominator) || denominator == 0.0) return ArcMatrix::Constant(kNaN);
    return inverse - (column / denominator) * (w.transpose() * inverse);
}

equilibrium::Jacobian PrincipalArc::inverse_jacobian_between(std::size_t i, double theta) {
    const double t = std::clamp(theta, 0.0, 1.0);
    if (t == 0.0 || i + 1 >= size()) return inverse_jacobian(i);
    if (t == 1.0) return inverse_jacobian(i + 1);
    return (1.0 - t) * inverse_jacobian(i) + t * inverse_jacobian(i + 1);
}

ArcMatrix PrincipalArc::speed_inverse_between(std::size_t i, double theta, double speed_mps) const {
    const double t = std::clamp(theta, 0.0, 1.0);
    ArcMatrix inverse = (1.0 - t) * node(i).unit_speed_inverse + t * node(i + 1).unit_speed_inverse;
    inverse.col(kSteer) *= speed_mps;
    return inverse;
}

bool PrincipalArc::step(int direction, int& evaluations) {
    const bool along = direction > 0;
    ArcEnd& end = along ? high_end_ : low_end_;
    bool& stopped = along ? stopped_high_ : stopped_low_;
    if (stopped || (options_.stop_at_ends && end.reached)) return false;
    double& h = along ? step_down_ : step_up_;
    const ArcOptions::CorrectorControl& control = along ? options_.towards_high_speed : options_.towards_low_speed;
    const ArcNode& from = along ? down_.back() : (up_.empty() ? down_.front() : up_.back());
    // The node before `from` on this side of the seed, if any (the seed
    // itself for the second node against the arc order): the corrector's
    // Hermite start (ArcOptions).
    const ArcNode* before = nullptr;
    if (along && down_.size() >= 2) before = &down_[down_.size() - 2];
    if (!along && !up_.empty()) before = up_.size() >= 2 ? &up_[up_.size() - 2] : &down_.front();
    auto give_up = [&] {
        stopped = true;
        if (end.reached) return false;  // past the end (stop_at_ends false): the end stands
        end.reached = true;
        end.status = PointStatus::not_converged;
        return false;
    };
    // An end of the arc: recorded where first met; the trace stops there
    // unless told to go on (stop_at_ends false).
    auto reach_end = [&](NoTurnReason why, bool at_fold) {
        if (!end.reached) {
            end.reached = true;
            end.reason = why;
            end.fold = at_fold;
        }
        return !options_.stop_at_ends;
    };
    if (static_cast<int>(size()) >= options_.max_nodes) return give_up();

    const double tolerance = options_.newton.residual_tolerance;
    // Whether this step's corrector starts at the Hermite extrapolation; a
    // corrector that fails from it is retried from the tangent's predictor
    // at the same step before the step is halved (at 1° of roll and
    // 340 km/h the extrapolation overshoots, and the halvings it caused
    // took 2000 nodes to reach −1.2° of steer where the tangent's took
    // 1079 to −3°).
    bool hermite = before != nullptr;
    // The step tried again at half its length (from the Hermite start when
    // there is one); false once it is below min_step.
    auto shorter = [&] {
        h *= options_.step_shrink;
        hermite = before != nullptr;
        return h >= options_.min_step;
    };
    while (true) {
        const ArcVector y_predicted = from.y + (direction * h) * from.tangent;
        ArcVector y = y_predicted;
        double before_length = kNaN;  // ‖from − before‖
        if (hermite) {
            // The corrector's first iterate: the cubic Hermite through the
            // last two nodes, extrapolated h past `from` and put back on
            // the corrector's hyperplane; it is O(h⁴) from the node the
            // corrector converges to instead of the tangent's O(h²).
            before_length = (from.y - before->y).norm();
            const std::array<double, 4> w = hermite_weights(1.0 + h / before_length, before_length);
            y = w[0] * before->y + (direction * w[1]) * before->tangent + w[2] * from.y +
                (direction * w[3]) * from.tangent;
            y -= from.tangent.dot(y - y_predicted) * from.tangent;
        }
        const ArcVector y_start = y;
        std::optional<vehicle::Configuration> c;
        bool converged = false;
        int iterations = 0, refreshes = 0;
        double previous_norm = std::numeric_limits<double>::infinity();
        // The chord matrix's inverse, with Broyden's update after each step
        // (as quasi_newton_solve's), from the node's A⁻¹.
        ArcMatrix inverse = from.augmented_inverse;
        // Zero until the first chord step sets them (read only when `broyden`).
        ArcVector F_last = ArcVector::Zero(), step_last = ArcVector::Zero();
        bool broyden = false;  // F_last and step_last hold the last chord step
        for (;; ++iterations) {
            if (sense_steer(y[kSteer]) > options_.max_steer_rad) break;
            c = configuration(y[kSteer], from.pitch_rad);
            if (!c) break;
            const State r = equilibrium::residual(v_, *c, unknowns(y));
            ++evaluations;
            const double norm = r.norm();
            if (!std::isfinite(norm)) break;
            if (norm < tolerance) {
                converged = true;
                break;
            }
            if (iterations >= options_.corrector_iterations) break;
            if (iterations > 0 && norm > control.contraction * previous_norm) {
                // The chord matrix no longer contracts well: linearise here
                // (a Newton step), at most `corrector_refreshes` times.
                if (refreshes >= options_.corrector_refreshes || norm > previous_norm) break;
                std::optional<ArcMatrix> A = augmented(unknowns(y), y[kSteer], c->pitch_rad, evaluations);
                if (!A) break;
                A->bottomRows<1>() = from.tangent.transpose();
                inverse = A->inverse();
                ++refreshes;
                broyden = false;
            }
            previous_norm = norm;
            ArcVector F;
            F.head<kSize>() = r;
            F[kSteer] = from.tangent.dot(y - y_predicted);
            if (control.broyden && broyden) {
                // Broyden's ("good") update so that the matrix agrees with
                // the last step, A s = ΔF: H ← H + (s − H ΔF) sᵀH / (sᵀ H ΔF).
                const ArcVector h_dF = inverse * (F - F_last);
                const double denominator = step_last.dot(h_dF);
                if (std::abs(denominator) > 0.0) {
                    inverse += ((step_last - h_dF) / denominator) * (step_last.transpose() * inverse);
                }
            }
            step_last = -(inverse * F);
            y += step_last;
            F_last = F;
            broyden = true;
        }
        // The corrector must stay near its predictor: farther than h it may
        // have left the branch.
        if (!converged || (y - y_predicted).norm() > h) {
            if (hermite) {
                hermite = false;
                continue;
            }
            if (!shorter()) return give_up();
            continue;
        }
        if (!along && hermite) {
            // The new segment's Hermite error at mid-segment, estimated from
            // the start's: extrapolating the cubic through the segment
            // before (length L) to θ = 1 + r, r = h/L, errs by
            // |y⁗| h⁴ (1 + r)²/(24 r²), interpolating the new one at its
            // middle by |y⁗| h⁴/384.
            const double r = h / before_length;
            const double mid_error = (y - y_start).norm() * r * r / (16.0 * (1.0 + r) * (1.0 + r));
            if (mid_error > options_.low_side_error_limit) {
                if (!shorter()) return give_up();
                continue;
            }
            const double growth4 = std::pow(options_.step_growth, 4);
            if (refreshes == 0 && mid_error * growth4 <= options_.low_side_error_target) {
                h = std::min(h * options_.step_growth, options_.max_step);
            }
        } else {
            const bool accurate_predictor =
                along && (y - y_predicted).norm() <= options_.growth_predictor_error * h;
            if (refreshes == 0 && (iterations <= control.growth_iterations || accurate_predictor)) {
                h = std::min(h * options_.step_growth, options_.max_step);
            }
        }

        ArcNode n;
        n.y = y;
        n.x = unknowns(y);
        n.steer_rad = y[kSteer];
        n.pitch_rad = c->pitch_rad;
        const equilibrium::Dynamics<double> d = equilibrium::evaluate_dynamics(v_, *c, n.x, false);
        n.speed_mps = equilibrium::rear_speed(*c, n.x, d).value_or(kNaN);
        n.reason = classify(v_, *c, n.x, d);
        if (!finish_node(n, from.tangent, evaluations)) {
            if (!shorter()) return give_up();
            continue;
        }
        const bool fold = sense_steer(n.tangent[kSteer]) >= 0.0;
        // dV/ds in arc order at the node: ∂V/∂(x, δ) along the tangent.
        const double speed_slope = n.speed_gradient.dot(y_scale_.cwiseProduct(n.tangent));
        if (!along && (n.speed_mps >= from.speed_mps || speed_slope <= 0.0) && !end.reached) {
            // Traced back past the walking-pace end, where the speed along
            // the family has its minimum (at very large steer it rises
            // again). A node is past it when it is as fast as `from`, or
            // when the speed already rises there against the arc order (a
            // minimum between the two nodes, which the speeds alone miss
            // when the step jumps it). The step is halved until it is
            // shorter than end_resolution; then the arc starts at `from`.
            if (h > options_.end_resolution && shorter()) continue;
            if (!reach_end(NoTurnReason::beyond_arc_start, false)) return false;
        }
        if (fold && n.reason == NoTurnReason::none && !end.reached && h > options_.end_resolution && shorter()) {
            // Past a turning point in δ: approached like the walking-pace end,
            // so that its reason is read at the fold.
            continue;
        }
        (along ? down_ : up_).push_back(n);
        if (n.reason != NoTurnReason::none) return reach_end(n.reason, false);
        if (fold && !end.reached) return reach_end(fold_reason(n), true);
        return true;
    }
}

NoTurnReason PrincipalArc::fold_reason(const ArcNode& n) const {
    // A turning point in δ: the equilibrium can take no more steer that way.
    // Its evidence is the tyre nearer its peak: the smaller ratio of the
    // lateral slope ∂F/∂λ at the node to that at zero slip (same load,
    // camber and κ), docs/model-choices.md.
    const std::optional<vehicle::Configuration> c = configuration(n.steer_rad, n.pitch_rad);
    const std::array<const tyre::Tyre*, 2> tyres{&v_.rear_wheel.tyre, &v_.front_wheel.tyre};
    const std::array<double, 2> camber{c ? c->rear.camber_rad : 0.0, c ? c->front.camber_rad : 0.0};
    double ratio[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    for (int i = 0; i < 2; ++i) {
        if (tyres[i]->kind == tyre::TyreModelKind::rigid) continue;
        const equilibrium::WheelUnknowns& u = equilibrium::kWheelUnknowns[i];
        const double slope = equilibrium::tyre_law_slopes(*tyres[i], n.x[u.slip], camber[i], n.x[u.load], n.x[u.kappa]).dFy_dslip;
        const double initial = equilibrium::tyre_law_slopes(*tyres[i], 0.0, camber[i], n.x[u.load], n.x[u.kappa]).dFy_dslip;
        ratio[i] = slope / initial;
    }
    return ratio[0] <= ratio[1] ? NoTurnReason::tyre_saturated_rear : NoTurnReason::tyre_saturated_front;
}

int PrincipalArc::cover_steer(double steer_rad) {
    int evaluations = 0;
    if (empty()) return evaluations;
    const double target = sense_steer(steer_rad);
    while (sense_steer(node(0).steer_rad) < target && step(-1, evaluations)) {
    }
    while (sense_steer(node(size() - 1).steer_rad) > target && step(+1, evaluations)) {
    }
    return evaluations;
}

int PrincipalArc::cover_all() {
    int evaluations = 0;
    if (empty()) return evaluations;
    while (step(-1, evaluations)) {
    }
    while (step(+1, evaluations)) {
    }
    return evaluations;
}

int PrincipalArc::cover_speed(double speed_mps) {
    int evaluations = 0;
    if (empty()) return evaluations;
    const bool as_needed = options_.speed_low_side_as_needed && options_.stop_at_ends;
    while ((!as_needed || node(0).speed_mps >= speed_mps) && step(-1, evaluations)) {
    }
    double fastest = 0.0;
    for (std::size_t i = 0; i < size(); ++i) fastest = std::max(fastest, node(i).speed_mps);
    while (fastest < speed_mps && step(+1, evaluations)) fastest = std::max(fastest, node(size() - 1).speed_mps);
    return evaluations;
}


ArcVector PrincipalArc::between(std::size_t i, double theta) const {
    const ArcNode& a = node(i);
    if (theta == 0.0) return a.y;
    const ArcNode& b = node(i + 1);
    if (theta == 1.0) return b.y;
    const std::array<double, 4> w = hermite_weights(theta, (b.y - a.y).norm());
    return w[0] * a.y + w[1] * a.tangent + w[2] * b.y + w[3] * b.tangent;
}

double PrincipalArc::steer_between(std::size_t i, double theta, double length) const {
    // between(i, θ)[kSteer] bit for bit: the same products and sums, for
    // one component.
    const ArcNode& a = node(i);
    if (theta == 0.0) return a.y[kSteer];
    const ArcNode& b = node(i + 1);
    if (theta == 1.0) return b.y[kSteer];
    return steer_with(hermite_weights(theta, length), a, b);
}

std::optional<std::pair<std::size_t, double>> PrincipalArc::first_crossing(double steer_rad) const {
    const double target = sense_steer(steer_rad);
    if (empty()) return std::nullopt;
    for (std::size_t i = 0; i < size(); ++i) {
        if (sense_steer(node(i).steer_rad) == target) return std::pair{i, 0.0};
        if (i + 1 == size()) break;
        double length = kNaN;  // ‖y_{i+1} − y_i‖ as between() has it, once a θ is needed
        auto u = [&](std::size_t j, double theta) {
            if (std::isnan(length)) length = (node(j + 1).y - node(j).y).norm();
            return sense_steer(steer_between(j, theta, length));
        };
        // Bracket [lo, hi] in θ with u(lo) > target ≥ u(hi).
        double lo = 0.0, hi = kNaN;
        if (sense_steer(node(i + 1).steer_rad) <= target && sense_steer(node(i).steer_rad) > target) {
            hi = 1.0;
        } else if (i + 2 == size() && high_end_.fold) {
            for (int k = 1; k <= kFoldSamples; ++k) {
                const double theta = static_cast<double>(k) / kFoldSamples;
                if (u(i, theta) <= target) {
                    hi = theta;
                    break;
                }
                lo = theta;
            }
        }
        if (std::isnan(hi)) continue;
        // Newton on u(θ) = target inside [lo, hi], from the secant.
        const ArcNode& a = node(i);
        const ArcNode& b = node(i + 1);
        const double u_lo = u(i, lo), u_hi = u(i, hi);
        double theta = u_lo > u_hi ? lo + (hi - lo) * (u_lo - target) / (u_lo - u_hi) : 0.5 * (lo + hi);
        for (int k = 0; k < kCrossingIterations; ++k) {
            const double g = u(i, theta) - target;
            if (g == 0.0) break;
            (g > 0.0 ? lo : hi) = theta;
            const double step = g / sense_steer(steer_with(hermite_weight_slopes(theta, length), a, b));
            // A Newton step this short ends it (θ may then sit on the bracket's end).
            if (std::abs(step) <= kCrossingTolerance) {
                theta = std::clamp(theta - step, lo, hi);
                break;
            }
            theta = theta - step > lo && theta - step < hi ? theta - step : 0.5 * (lo + hi);
        }
        return std::pair{i, theta};
    }
    return std::nullopt;
}

}  // namespace steadyturn::solver
