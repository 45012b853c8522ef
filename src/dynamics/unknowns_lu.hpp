#pragma once
// The 15×15 Jacobian ∂e/∂z of the equations of motion in their unknowns
// (dynamics/unknowns_jacobian.hpp), factorised with the slipping tyres' rows
// eliminated first when both tyres slip.
//
// A slipping tyre's rows are S − S_law(N) and F − F_law(N): the identity in
// its own (S, F), and otherwise non-zero only in the N columns. When both
// tyres slip their S, F are the last four unknowns t, after the nine speed
// rates and the two loads k, and the system is
//   [J_kk  J_kt] [y]   [b_k]
//   [J_tk  I   ] [w] = [b_t],
// so (J_kk − J_kt J_tk) y = b_k − J_kt b_t and then w = b_t − J_tk y: one LU
// of 11×11 instead of 15×15 (about 2.5× fewer operations), the same solution
// to round-off (Gaussian elimination on the identity block first, whose
// pivots are exactly 1). With a rigid tyre (its S, F rows are rolling
// constraints) the whole 15×15 matrix is factorised.

#include <Eigen/Dense>

#include "dynamics/unknowns_jacobian.hpp"

namespace steadyturn::dynamics {

class UnknownsLU {
public:
    // Factorises J; whether the tyre rows are eliminated follows from the
    // model's tyres.
    void compute(const Model& m, const UnknownsMatrix& J);

    // The solution x of J x = b, column by column (b: 15 × C).
    template <int C>
    Eigen::Matrix<double, kUnknownCount, C> solve(const Eigen::Matrix<double, kUnknownCount, C>& b) const {
        if (!eliminated_) return full_.solve(b);
        Eigen::Matrix<double, kUnknownCount, C> x;
        const Eigen::Matrix<double, kKept, C> b_kept =
            b.template topRows<kKept>() - kept_tyre_.lazyProduct(b.template bottomRows<kTyreRows>());
        x.template topRows<kKept>() = reduced_.solve(b_kept);
        x.template bottomRows<kTyreRows>() =
            b.template bottomRows<kTyreRows>() - tyre_kept_.lazyProduct(x.template topRows<kKept>());
        return x;
    }

private:
    static constexpr int kTyreRows = 4;  // S_r, F_r, S_f, F_f: the last four unknowns
    static constexpr int kKept = kUnknownCount - kTyreRows;
    static_assert(kLongitudinalRear == kKept && kLateralFront == kUnknownCount - 1);
    bool eliminated_ = false;
    Eigen::Matrix<double, kKept, kTyreRows> kept_tyre_;  // J_kt
    Eigen::Matrix<double, kTyreRows, kKept> tyre_kept_;  // J_tk
    // Partial pivoting: the mass matrix bordered by the contact rows, well
    // conditioned wherever the pitch root exists; a singular one shows as a
    // non-finite solution.
    Eigen::PartialPivLU<Eigen::Matrix<double, kKept, kKept>> reduced_;
    Eigen::PartialPivLU<UnknownsMatrix> full_;
};

}  // namespace steadyturn::dynamics
