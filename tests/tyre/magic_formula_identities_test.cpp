// Identities of the Sharp 2004 Magic Formula (MODEL.md §7) that hold for any
// parameter values: zero force at the origin, slopes at the origin equal to
// the stiffnesses of eqs. (10) and (12), the peak D_y bounds the pure side
// force, combined slip only takes force away, and the scaling factors act
// where MODEL.md §7 says.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "io/units.hpp"
#include "support/autodiff.hpp"
#include "support/shipped_tyres.hpp"
#include "tyre/magic_formula.hpp"

namespace steadyturn::test {
namespace {

using tyre::MagicFormulaParams;

constexpr double kDegToRad = io::kRadPerDeg;

// Central-difference step for λ and γ (rad). Truncation error h²/6·|f'''|:
// for the side force |f'''| ≲ K_yα·B_y²·5 ≈ 3e4·15²·5 ≈ 3e7 N/rad³, giving
// ≲ 6e-4 N/rad (2e-8 of K_yα); round-off ε·|F|/h ≈ 1e-16·1 N / 1e-5 ≈ 1e-11
// N/rad. The largest error seen is 6e-9 of the stiffness, so 1e-6 relative
// holds with a margin of 50 over the estimate and still fails for any wrong
// factor in the stiffness.
constexpr double kStep_rad = 1e-5;
constexpr double kFiniteDifferenceRelTol = 1e-6;
// AutoDiff and the closed-form stiffness differ only by rounding.
constexpr double kExactRelTol = 1e-12;

double fy(const MagicFormulaParams& p, double slip, double camber, double load, double kappa = 0.0) {
    return tyre::magic_formula(p, slip, camber, load, kappa).Fy_N;
}

// `p` with one scaling factor changed.
MagicFormulaParams with_scaling(MagicFormulaParams p, double tyre::MFScaling::*factor, double value) {
    p.scaling.*factor = value;
    return p;
}

class MagicFormulaIdentities : public ::testing::TestWithParam<ShippedTyreCase> {
protected:
    MagicFormulaParams params() const { return load_shipped_tyre(GetParam().file).magic; }
};

TEST_P(MagicFormulaIdentities, NoForceOrMomentAtTheOrigin) {
    const MagicFormulaParams p = params();
    for (const double load : GetParam().loads_N) {
        const tyre::TyreForces<double> f = tyre::magic_formula(p, 0.0, 0.0, load, 0.0);
        EXPECT_EQ(f.Fy_N, 0.0) << load;
        EXPECT_EQ(f.Fx_N, 0.0) << load;
        EXPECT_EQ(f.Mz_Nm, 0.0) << load;
    }
}

TEST_P(MagicFormulaIdentities, SlopesAtTheOriginAreTheStiffnessesOfEqs10And12) {
    const MagicFormulaParams p = params();
    for (const double load : GetParam().loads_N) {
        const double Kya = tyre::mf_cornering_stiffness_Kya(p, load, 0.0);
        const double Kyg = tyre::mf_camber_stiffness_Kyg(p, load);
        const double dFy_dslip = (fy(p, kStep_rad, 0.0, load) - fy(p, -kStep_rad, 0.0, load)) / (2 * kStep_rad);
        const double dFy_dcamber = (fy(p, 0.0, kStep_rad, load) - fy(p, 0.0, -kStep_rad, load)) / (2 * kStep_rad);
        EXPECT_NEAR(dFy_dslip, Kya, kFiniteDifferenceRelTol * Kya) << load;
        EXPECT_NEAR(dFy_dcamber, Kyg, kFiniteDifferenceRelTol * Kyg) << load;

        const tyre::TyreForces<Dual> d = magic_formula_dual(p, 0.0, 0.0, load, 0.0);
        EXPECT_NEAR(d.Fy_N.derivatives()[kSlip], Kya, kExactRelTol * Kya) << load;
        EXPECT_NEAR(d.Fy_N.derivatives()[kCamber], Kyg, kExactRelTol * Kyg) << load;
    }
}

TEST_P(MagicFormulaIdentities, PureSideForceNeverExceedsThePeakDy) {
    // Dense sweep over ±60° slip at zero camber, 0.01° apart.
    constexpr double kSweep_deg = 60.0;
    constexpr double kSweepStep_deg = 0.01;
    const int steps = static_cast<int>(std::lround(2 * kSweep_deg / kSweepStep_deg));
    const MagicFormulaParams p = params();
    for (const double load : GetParam().loads_N) {
        const double Dy = tyre::mf_lateral_peak_Dy(p, load, 0.0);
        double largest = 0.0;
        for (int i = 0; i <= steps; ++i) {
            const double slip = (-kSweep_deg + i * kSweepStep_deg) * kDegToRad;
            largest = std::max(largest, std::abs(fy(p, slip, 0.0, load)));
        }
        EXPECT_LE(largest, Dy) << load;
        // The sweep reaches well into the saturated range (C_y < 1: no peak,
        // an asymptote), so the bound is tested where it matters.
        constexpr double kReachedFractionOfDy = 0.5;
        EXPECT_GT(largest, kReachedFractionOfDy * Dy) << load;
    }
}

TEST_P(MagicFormulaIdentities, CombinedSlipNeverRaisesEitherForce) {
    const MagicFormulaParams p = params();
    const double cambers_deg[] = {0.0, 15.0, 40.0};
    for (const double load : GetParam().loads_N) {
        for (const double camber_deg : cambers_deg) {
            const double camber = camber_deg * kDegToRad;
            for (int s = -20; s <= 20; ++s) {
                const double slip = s * kDegToRad;  // 1° apart
                const double pure_Fy = fy(p, slip, camber, load, 0.0);
                for (int k = -30; k <= 30; ++k) {
                    if (k == 0) continue;
                    const double kappa = 0.01 * k;
                    const tyre::TyreForces<double> f = tyre::magic_formula(p, slip, camber, load, kappa);
                    const double pure_Fx = tyre::magic_formula(p, 0.0, camber, load, kappa).Fx_N;
                    EXPECT_LE(std::abs(f.Fx_N), std::abs(pure_Fx)) << load << " " << slip << " " << kappa;
                    EXPECT_LE(std::abs(f.Fy_N), std::abs(pure_Fy)) << load << " " << slip << " " << kappa;
                    if (s != 0) {
                        EXPECT_LT(std::abs(f.Fx_N), std::abs(pure_Fx));
                    }
                }
            }
        }
    }
}

TEST_P(MagicFormulaIdentities, LKYCScalesTheCamberSlopeAtTheOrigin) {
    constexpr double kLKYC = 1.1;
    const MagicFormulaParams p = params();
    const MagicFormulaParams scaled = with_scaling(p, &tyre::MFScaling::LKYC, kLKYC);
    for (const double load : GetParam().loads_N) {
        const double base = magic_formula_dual(p, 0.0, 0.0, load, 0.0).Fy_N.derivatives()[kCamber];
        const double with = magic_formula_dual(scaled, 0.0, 0.0, load, 0.0).Fy_N.derivatives()[kCamber];
        EXPECT_NEAR(with / base, kLKYC, kExactRelTol) << load;
        // The camber force itself rises (MODEL.md §7: by 10-14 %).
        EXPECT_GT(fy(scaled, 0.0, 30 * kDegToRad, load), fy(p, 0.0, 30 * kDegToRad, load));
    }
}

TEST_P(MagicFormulaIdentities, LMUYHalvesDyAndKeepsTheStiffnesses) {
    constexpr double kLMUY = 0.5;
    const MagicFormulaParams p = params();
    const MagicFormulaParams scaled = with_scaling(p, &tyre::MFScaling::LMUY, kLMUY);
    for (const double load : GetParam().loads_N) {
        for (const double camber : {0.0, 30 * kDegToRad}) {
            EXPECT_NEAR(tyre::mf_lateral_peak_Dy(scaled, load, camber) / tyre::mf_lateral_peak_Dy(p, load, camber),
                        kLMUY, kExactRelTol);
        }
        const Eigen::Matrix<double, 11, 1> base = magic_formula_dual(p, 0.0, 0.0, load, 0.0).Fy_N.derivatives();
        const Eigen::Matrix<double, 11, 1> with = magic_formula_dual(scaled, 0.0, 0.0, load, 0.0).Fy_N.derivatives();
        EXPECT_NEAR(with[kSlip], base[kSlip], kExactRelTol * base[kSlip]) << load;
        EXPECT_NEAR(with[kCamber], base[kCamber], kExactRelTol * base[kCamber]) << load;
        // Far out in slip the force is the scaled peak's share.
        const double far_slip = 30 * kDegToRad;
        EXPECT_LT(fy(scaled, far_slip, 0.0, load), kLMUY * tyre::mf_lateral_peak_Dy(p, load, 0.0));
    }
}

INSTANTIATE_TEST_SUITE_P(ShippedTyres, MagicFormulaIdentities, ::testing::ValuesIn(kShippedMagicFormulaTyres),
                         [](const auto& info) { return shipped_case_name(info.param); });

}  // namespace
}  // namespace steadyturn::test
