// tyre::magic_formula computes the terms several of Sharp 2004's equations
// read (K_xκ of eq. (5); D_y, K_yα, B_y of eqs. (8), (10), (11) at γ and at
// γ = 0) once, and atan_of returns ±0 for ±0 without calling atan. Both are
// meant to change no bit of any output: here the formula is composed afresh
// from the per-equation functions, each recomputing its own terms, as
// eqs. (23)–(31) read, and compared with magic_formula for exact equality
// (values and every derivative) over slips, cambers, loads and κ that include
// the (signed) zeros where the shortcuts act. The atan shortcut has its own
// test against std::atan, and cos_of_atan (cos(atan x) as 1/√(1 + x²), which
// both compositions use) its own against cos(atan x).

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "support/autodiff.hpp"
#include "support/shipped_tyres.hpp"
#include "tyre/magic_formula.hpp"

namespace steadyturn::test {
namespace {

using tyre::MagicFormulaParams;

// Eqs. (23)–(31) as the paper writes them, every term computed where it is used.
template <class T>
tyre::TyreForces<T> composed_afresh(const MagicFormulaParams& p, const T& slip, const T& camber, const T& load,
                                    const T& kappa) {
    using std::cos;
    using std::sqrt;
    const T zero = T(0.0);
    const T Fx = T(tyre::mf_longitudinal_loss(p, slip, kappa) * tyre::mf_pure_Fx0(p, load, kappa));
    const T loss = tyre::mf_lateral_loss(p, slip, kappa);
    const T Fy = T(loss * tyre::mf_pure_Fy0(p, slip, camber, load));
    const T Fy_no_camber = T(loss * tyre::mf_pure_Fy0(p, slip, zero, load));
    const tyre::MFAligningTerms<T> a =
        tyre::mf_aligning_terms(p, slip, camber, load, tyre::mf_lateral_By(p, load, camber));
    const T k = T(tyre::mf_slip_stiffness_Kxk(p, load) * kappa / tyre::mf_cornering_stiffness_Kya(p, load, zero));
    const tyre::MFCombinedLambdas<T> lam = tyre::combined_slip_lambdas(slip, a.SHr, k);
    const T Mzt = T(-a.Dt * cos(tyre::mf_shape(p.aligning.Ct, a.Bt, a.Et, lam.lambda_t)) /
                    sqrt(T(1.0 + slip * slip)) * Fy_no_camber);
    const T Mzr = T(a.Dr * tyre::cos_of_atan(T(a.Br * lam.lambda_r)));
    return {Fx, Fy, T(Mzt + Mzr)};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof(double)) == 0; }

// Inputs: signed zeros and values across the range of the maps.
const std::vector<double> kSlips{0.0, -0.0, 0.01, -0.03, 0.2};
const std::vector<double> kCambers{0.0, -0.0, 0.3, -0.7, 0.95};
const std::vector<double> kKappas{0.0, -0.0, 2e-4, -0.01, 0.1};

class MagicFormulaSharedTerms : public ::testing::TestWithParam<ShippedTyreCase> {};

TEST_P(MagicFormulaSharedTerms, ValuesAreBitIdenticalToTheFreshComposition) {
    const MagicFormulaParams p = load_shipped_tyre(GetParam().file).magic;
    int compared = 0;
    for (const double load : GetParam().loads_N) {
        for (const double slip : kSlips) {
            for (const double camber : kCambers) {
                for (const double kappa : kKappas) {
                    const tyre::TyreForces<double> a = tyre::magic_formula(p, slip, camber, load, kappa);
                    const tyre::TyreForces<double> b = composed_afresh(p, slip, camber, load, kappa);
                    EXPECT_TRUE(same_bits(a.Fx_N, b.Fx_N)) << slip << " " << camber << " " << load << " " << kappa;
                    EXPECT_TRUE(same_bits(a.Fy_N, b.Fy_N)) << slip << " " << camber << " " << load << " " << kappa;
                    EXPECT_TRUE(same_bits(a.Mz_Nm, b.Mz_Nm)) << slip << " " << camber << " " << load << " " << kappa;
                    ++compared;
                }
            }
        }
    }
    EXPECT_EQ(compared, 375);
}

TEST_P(MagicFormulaSharedTerms, DerivativesAreBitIdenticalToTheFreshComposition) {
    const MagicFormulaParams p = load_shipped_tyre(GetParam().file).magic;
    const double load = GetParam().loads_N[1];
    for (const double slip : kSlips) {
        for (const double camber : kCambers) {
            for (const double kappa : kKappas) {
                const tyre::TyreForces<Dual> a = magic_formula_dual(p, slip, camber, load, kappa);
                const tyre::TyreForces<Dual> b = composed_afresh(p, seeded(slip, kSlip), seeded(camber, kCamber),
                                                                 seeded(load, kLoad), seeded(kappa, kKappa));
                for (const auto& [x, y] : {std::pair{a.Fx_N, b.Fx_N}, {a.Fy_N, b.Fy_N}, {a.Mz_Nm, b.Mz_Nm}}) {
                    EXPECT_TRUE(same_bits(x.value(), y.value()));
                    for (int i = 0; i < Dual::DerType::RowsAtCompileTime; ++i) {
                        EXPECT_TRUE(same_bits(x.derivatives()[i], y.derivatives()[i]))
                            << "direction " << i << " at " << slip << " " << camber << " " << kappa;
                    }
                }
            }
        }
    }
}

// atan_of's shortcut: atan(±0) is ±0 (C Annex F), and d atan = dx there.
TEST(AtanOf, ZeroIsReturnedWithItsSignAndDerivatives) {
    EXPECT_TRUE(same_bits(tyre::atan_of(0.0), std::atan(0.0)));
    EXPECT_TRUE(same_bits(tyre::atan_of(-0.0), std::atan(-0.0)));
    EXPECT_TRUE(std::signbit(tyre::atan_of(-0.0)));
    const Dual x = seeded(0.0, kSlip);
    const Dual y = tyre::atan_of(Dual(3.0 * x));
    EXPECT_EQ(y.value(), 0.0);
    EXPECT_EQ(y.derivatives()[kSlip], 3.0);
    EXPECT_EQ(tyre::atan_of(1.0), std::atan(1.0));
}

// cos_of_atan, 1/√(1 + x²) for cos(atan x) (an exact identity): against
// std::cos(std::atan(x)) to 4 ε absolute where |x| ≤ 10 (both rounded in
// double; the composition's own error is its atan's, up to ulp(π/2)),
// against the identity in long double to 2 ulp up to |x| = 1e6 (where
// cos(atan x) itself loses digits: atan x rounds near π/2), and its
// derivative against d/dx cos(atan x) = −x (1 + x²)^(−3/2) to 1e-15; at 0
// the value 1 and the slope 0 exactly.
TEST(CosOfAtan, IsTheCosineOfTheArctangentToRoundOff) {
    const double ulp = std::numeric_limits<double>::epsilon();
    for (int k = -60; k <= 60; ++k) {
        for (const double sign : {-1.0, 1.0}) {
            const double x = sign * std::pow(10.0, k / 10.0);
            const double c = tyre::cos_of_atan(x);
            const long double wide = 1.0L / std::sqrt(1.0L + static_cast<long double>(x) * x);
            EXPECT_LE(std::abs(c - static_cast<double>(wide)), 2.0 * ulp * c) << x;
            if (std::abs(x) <= 10.0) {
                // Absolute: the composition's atan rounds to ulp(atan x) ≤ ulp(π/2).
                EXPECT_LE(std::abs(c - std::cos(std::atan(x))), 4.0 * ulp) << x;
            }
            const Dual d = tyre::cos_of_atan(seeded(x, kSlip));
            const double slope = -x * std::pow(1.0 + x * x, -1.5);
            EXPECT_NEAR(d.derivatives()[kSlip], slope, 1e-15 * std::abs(slope)) << x;
        }
    }
    const Dual at_zero = tyre::cos_of_atan(seeded(0.0, kSlip));
    EXPECT_EQ(at_zero.value(), 1.0);
    EXPECT_EQ(at_zero.derivatives()[kSlip], 0.0);
}

INSTANTIATE_TEST_SUITE_P(ShippedTyres, MagicFormulaSharedTerms, ::testing::ValuesIn(kShippedMagicFormulaTyres),
                         [](const auto& info) { return shipped_case_name(info.param); });

}  // namespace
}  // namespace steadyturn::test
