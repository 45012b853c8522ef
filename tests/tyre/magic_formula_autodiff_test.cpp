// Differentiating through the Magic Formula with Eigen's AutoDiffScalar, as
// the equilibrium does (MODEL.md §6): finite everywhere the solver may start,
// in particular at λ = κ = 0 and γ = 0 (the √(β² + k²) of eqs. (30), (31) and
// the |γ| of eqs. (18), (19)), and equal to finite differences elsewhere.

#include <gtest/gtest.h>

#include <cmath>

#include "io/units.hpp"
#include "support/autodiff.hpp"
#include "support/shipped_tyres.hpp"
#include "tyre/magic_formula.hpp"

namespace steadyturn::test {
namespace {

using Gradient = Eigen::Matrix<double, 11, 1>;

void expect_finite(const Gradient& g, const char* what) {
    for (int i = 0; i < g.size(); ++i) EXPECT_TRUE(std::isfinite(g[i])) << what << " direction " << i;
}

class MagicFormulaAutoDiff : public ::testing::TestWithParam<ShippedTyreCase> {};

TEST_P(MagicFormulaAutoDiff, DerivativesAreFiniteAtZeroSlipZeroKappaZeroCamber) {
    const tyre::MagicFormulaParams p = load_shipped_tyre(GetParam().file).magic;
    for (const double load : GetParam().loads_N) {
        // The corners the solver starts from: the origin, and each slip alone 0.
        const double points[][3] = {{0.0, 0.0, 0.0}, {0.0, 0.3, 0.0}, {0.02, 0.0, 0.0}, {0.0, 0.0, 0.01}};
        for (const auto& x : points) {
            const tyre::TyreForces<Dual> f = magic_formula_dual(p, x[0], x[1], load, x[2]);
            expect_finite(f.Fx_N.derivatives(), "Fx");
            expect_finite(f.Fy_N.derivatives(), "Fy");
            expect_finite(f.Mz_Nm.derivatives(), "Mz");
        }
    }
}

// Central differences in each input, with a step of 1e-5 of the input's
// scale (0.1 rad of slip, 1 rad of camber, the load, 0.1 of κ). Relative to
// the output's rate per unit scale, truncation is ~(1e-5)²·10 ≈ 1e-9 (third
// derivatives are ~10 times the first, per unit scale) and round-off
// ε/1e-5 ≈ 2e-11; the largest error seen over these points is 3e-10, so 1e-8
// leaves a margin of 30 and still fails for a derivative wrong in its fifth
// digit.
constexpr double kRelStep = 1e-5;
constexpr double kFiniteDifferenceRelTol = 1e-8;

TEST_P(MagicFormulaAutoDiff, DerivativesEqualFiniteDifferencesAwayFromKinks) {
    const tyre::MagicFormulaParams p = load_shipped_tyre(GetParam().file).magic;
    const double load = GetParam().loads_N[1];
    // Slip (rad), camber (rad), kappa: combined slip, and κ = 0 with β ≠ 0
    // where the λ_t = β shortcut of combined_slip_lambdas() is taken.
    const double points[][3] = {{0.03, 0.4, 0.02}, {-0.05, -0.2, -0.04}, {0.03, 0.4, 0.0}, {0.1, 0.1, 0.1}};
    const double scales[] = {0.1, 1.0, load, 0.1};  // λ, γ (rad), Fz (N), κ
    for (const auto& x : points) {
        const tyre::TyreForces<Dual> d = magic_formula_dual(p, x[0], x[1], load, x[2]);
        const auto eval = [&](const double* v) { return tyre::magic_formula(p, v[0], v[1], v[2], v[3]); };
        for (int input = 0; input < 4; ++input) {
            double plus[] = {x[0], x[1], load, x[2]};
            double minus[] = {x[0], x[1], load, x[2]};
            const double h = kRelStep * scales[input];
            plus[input] += h;
            minus[input] -= h;
            const tyre::TyreForces<double> fp = eval(plus);
            const tyre::TyreForces<double> fm = eval(minus);
            const double dFx = (fp.Fx_N - fm.Fx_N) / (2 * h);
            const double dFy = (fp.Fy_N - fm.Fy_N) / (2 * h);
            const double dMz = (fp.Mz_Nm - fm.Mz_Nm) / (2 * h);
            // Scale of each output's derivative: its size per unit input.
            const double force_rate = tyre::mf_lateral_peak_Dy(p, load, 0.0) / scales[input];
            const double moment_rate = force_rate * p.R0_m;
            EXPECT_NEAR(d.Fx_N.derivatives()[input], dFx, kFiniteDifferenceRelTol * force_rate) << input;
            EXPECT_NEAR(d.Fy_N.derivatives()[input], dFy, kFiniteDifferenceRelTol * force_rate) << input;
            EXPECT_NEAR(d.Mz_Nm.derivatives()[input], dMz, kFiniteDifferenceRelTol * moment_rate) << input;
        }
    }
}

TEST_P(MagicFormulaAutoDiff, ValuesEqualTheDoubleEvaluation) {
    const tyre::MagicFormulaParams p = load_shipped_tyre(GetParam().file).magic;
    const double load = GetParam().loads_N[2];
    const tyre::TyreForces<Dual> d = magic_formula_dual(p, 0.04, 0.5, load, -0.03);
    const tyre::TyreForces<double> f = tyre::magic_formula(p, 0.04, 0.5, load, -0.03);
    EXPECT_DOUBLE_EQ(d.Fx_N.value(), f.Fx_N);
    EXPECT_DOUBLE_EQ(d.Fy_N.value(), f.Fy_N);
    EXPECT_DOUBLE_EQ(d.Mz_Nm.value(), f.Mz_Nm);
}

INSTANTIATE_TEST_SUITE_P(ShippedTyres, MagicFormulaAutoDiff, ::testing::ValuesIn(kShippedMagicFormulaTyres),
                         [](const auto& info) { return shipped_case_name(info.param); });

}  // namespace
}  // namespace steadyturn::test
