#pragma once
// Damped Newton for one small square system, in the shape of Ceres'
// TinySolver: plain Options and Summary, a status per solve, nothing
// allocated. The problem supplies residual-and-Jacobian evaluations.

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace steadyturn::solver {

struct NewtonOptions {
    // MODEL.md §6: solved means ‖r‖₂ < 1e-10 for the scaled residual.
    double residual_tolerance = 1e-10;
    int max_iterations = 40;
    // Extra full steps taken after convergence while they keep lowering ‖r‖:
    // one step from 1e-10 reaches round-off, which the benchmarks at 1e-8
    // relative need.
    int polish_steps = 1;
    // Backtracking (Armijo) on ½‖r‖²: accept t when ‖r(x + t dx)‖ ≤ (1 − c t)‖r(x)‖.
    double armijo_c = 1e-4;
    double step_shrink = 0.5;
    int max_backtracks = 30;
};

enum class NewtonStatus { converged, max_iterations, singular_jacobian, line_search_failed, non_finite };

struct NewtonSummary {
    NewtonStatus status = NewtonStatus::non_finite;
    int iterations = 0;
    int residual_evaluations = 0;  // every evaluation, with or without Jacobian
    double residual_norm = std::numeric_limits<double>::quiet_NaN();
};

// `evaluate(x, r, J)` fills r(x) and ∂r/∂x. x holds the start and, on return,
// the last accepted iterate.
template <int N, class Evaluate>
NewtonSummary newton_solve(Evaluate&& evaluate, Eigen::Matrix<double, N, 1>& x,
                           const NewtonOptions& options) {
    using Vector = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;
    NewtonSummary summary;
    Vector r, r_trial;
    Matrix J, J_trial;
    evaluate(x, r, J);
    ++summary.residual_evaluations;
    double norm = r.norm();
    summary.residual_norm = norm;
    if (!std::isfinite(norm)) return summary;

    int polish_left = options.polish_steps;
    Eigen::PartialPivLU<Matrix> lu;
    while (true) {
        const bool converged = norm < options.residual_tolerance;
        if (converged && polish_left == 0) break;
        if (summary.iterations >= options.max_iterations) {
            summary.status = converged ? NewtonStatus::converged : NewtonStatus::max_iterations;
            return summary;
        }
        lu.compute(J);
        const Vector dx = lu.solve(-r);
        if (!dx.allFinite() || !(std::abs(lu.determinant()) > 0.0)) {
            summary.status = converged ? NewtonStatus::converged : NewtonStatus::singular_jacobian;
            return summary;
        }
        double t = 1.0;
        bool accepted = false;
        for (int k = 0; k <= options.max_backtracks; ++k, t *= options.step_shrink) {
            const Vector x_trial = x + t * dx;
            evaluate(x_trial, r_trial, J_trial);
            ++summary.residual_evaluations;
            const double trial_norm = r_trial.norm();
            if (std::isfinite(trial_norm) && trial_norm <= (1.0 - options.armijo_c * t) * norm) {
                x = x_trial;
                r = r_trial;
                J = J_trial;
                norm = trial_norm;
                accepted = true;
                break;
            }
            if (converged) break;  // a polish step is only taken whole
        }
        ++summary.iterations;
        summary.residual_norm = norm;
        if (converged) {
            if (!accepted) break;
            --polish_left;
            continue;
        }
        if (!accepted) {
            summary.status = NewtonStatus::line_search_failed;
            return summary;
        }
    }
    summary.status = NewtonStatus::converged;
    return summary;
}

}  // namespace steadyturn::solver
