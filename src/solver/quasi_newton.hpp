#pragma once
// Newton's method for a square system whose Jacobian costs several residuals
// (the steady-turn residual: one linearisation costs about seven), for the
// many similar solves of a continuation. Same shape, options, summary and
// stopping test as solver/newton.hpp, so the roots are the same; what
// differs is how often the Jacobian is computed:
//
//  - trial points are evaluated without the Jacobian;
//  - a step reuses the last inverse Jacobian (a chord step) while the step
//    before shrank ‖r‖ by `chord_contraction`; Broyden's update of that
//    inverse after each step (Sherman–Morrison form, no refactorisation)
//    makes the reuse converge superlinearly;
//  - otherwise, and whenever a chord step fails the Armijo test, the
//    Jacobian is computed afresh and a Newton step (with backtracking) taken;
//  - a continuation passes in the inverse Jacobian its previous solve ended
//    with (one grid step away, so chord steps on it contract by about that
//    step) and gets back the inverse of the last Jacobian computed here,
//    without Broyden's updates, which fit this solve's steps and would fit
//    the next solve's worse. Passing the inverse saves a factorisation per
//    solve.

#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "solver/newton.hpp"

namespace steadyturn::solver {

struct QuasiNewtonOptions : NewtonOptions {
    // A chord step follows a step that shrank ‖r‖ at least this much: the
    // iterate is then where the Jacobian barely changes, and four chord
    // steps (four residuals) still cost less than one linearisation.
    double chord_contraction = 0.1;
    // Polish (after ‖r‖ < residual_tolerance): chord steps contract less than
    // Newton's, so up to this many are taken, stopping once ‖r‖ is below
    // `polish_floor`. There the solution is within ~1e-12 relative of a
    // solve polished to round-off (~1e-16, rows summing terms of order one),
    // far inside the 1e-10 agreement the map promises with `point`; further
    // steps would each cost a residual for digits no output shows.
    int chord_polish_steps = 4;
    double polish_floor = 1e-13;
    // Broyden's update is skipped for steps from ‖r‖ under this floor, where
    // round-off is more than ~1 % of the change Δr it fits.
    double broyden_floor = 1e-12;
};

// `evaluate(x, r, J)` fills r(x) and, when the pointer J is not null, ∂r/∂x.
// x holds the start and, on return, the last accepted iterate.
// `inverse_jacobian`, in: when finite, the inverse of an approximation of
// ∂r/∂x near the start (else NaN); out: the inverse of the last Jacobian
// computed, or what was given.
template <int N, class Evaluate>
NewtonSummary quasi_newton_solve(Evaluate&& evaluate, Eigen::Matrix<double, N, 1>& x,
                                 const QuasiNewtonOptions& options, Eigen::Matrix<double, N, N>& inverse_jacobian) {
    using Vector = Eigen::Matrix<double, N, 1>;
    using Matrix = Eigen::Matrix<double, N, N>;
    NewtonSummary summary;
    Vector r, r_trial;
    Matrix jacobian;
    // The inverse of the matrix the steps use: inverse_jacobian, then with
    // Broyden's updates.
    Matrix inverse;
    bool fresh = false;         // the steps use ∂r/∂x at x
    double contraction = 1.0;   // ‖r‖ after the last step / before it
    Eigen::PartialPivLU<Matrix> lu;
    auto relinearise = [&] {
        evaluate(x, r, &jacobian);
        ++summary.residual_evaluations;
        fresh = true;
        lu.compute(jacobian);
        inverse_jacobian = lu.inverse();
        inverse = inverse_jacobian;
        return std::abs(lu.determinant()) > 0.0 && inverse.allFinite();
    };

    bool invertible;
    if (inverse_jacobian.allFinite()) {
        evaluate(x, r, static_cast<Matrix*>(nullptr));
        ++summary.residual_evaluations;
        inverse = inverse_jacobian;
        invertible = true;
        contraction = 0.0;  // try the given matrix as if the last step had contracted well
    } else {
        invertible = relinearise();
    }
    double norm = r.norm();
    summary.residual_norm = norm;
    if (!std::isfinite(norm)) return summary;
    if (!invertible) {
        summary.status = NewtonStatus::singular_jacobian;
        return summary;
    }

    int polish_left = options.chord_polish_steps;
    while (true) {
        const bool converged = norm < options.residual_tolerance;
        if (converged && (polish_left == 0 || norm < options.polish_floor)) break;
        if (summary.iterations >= options.max_iterations) {
            summary.status = converged ? NewtonStatus::converged : NewtonStatus::max_iterations;
            return summary;
        }
        const bool chord = !fresh && contraction <= options.chord_contraction;
        if (!fresh && !chord && !relinearise()) {
            summary.status = converged ? NewtonStatus::converged : NewtonStatus::singular_jacobian;
            return summary;
        }
        const Vector dx = -inverse * r;
        double t = 1.0;
        bool accepted = false;
        for (int k = 0; k <= options.max_backtracks; ++k, t *= options.step_shrink) {
            const Vector step = t * dx;
            evaluate(x + step, r_trial, static_cast<Matrix*>(nullptr));
            ++summary.residual_evaluations;
            const double trial_norm = r_trial.norm();
            if (std::isfinite(trial_norm) && trial_norm <= (1.0 - options.armijo_c * t) * norm) {
                if (norm >= options.broyden_floor) {
                    // Broyden's ("good") update of the inverse H so that the
                    // matrix agrees with this step, J s = Δr:
                    // H ← H + (s − H Δr) sᵀH / (sᵀ H Δr).
                    const Vector h_dr = inverse * (r_trial - r);
                    const double denominator = step.dot(h_dr);
                    if (std::abs(denominator) > 0.0) {
                        inverse += ((step - h_dr) / denominator) * (step.transpose() * inverse);
                    }
                }
                x += step;
                r = r_trial;
                contraction = trial_norm / norm;
                norm = trial_norm;
                fresh = false;
                accepted = true;
                break;
            }
            if (converged || chord) break;  // polish and chord steps are only taken whole
        }
        ++summary.iterations;
        summary.residual_norm = norm;
        if (accepted) {
            if (converged) --polish_left;
            continue;
        }
        if (chord) {
            // The old matrix no longer contracts: retake the step with a
            // fresh Jacobian.
            if (relinearise()) continue;
            summary.status = converged ? NewtonStatus::converged : NewtonStatus::singular_jacobian;
            return summary;
        }
        if (converged) break;  // the polish step gained nothing
        summary.status = NewtonStatus::line_search_failed;
        return summary;
    }
    summary.status = NewtonStatus::converged;
    return summary;
}

}  // namespace steadyturn::solver
