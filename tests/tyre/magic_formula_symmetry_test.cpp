// Left/right symmetry of the Sharp 2004 fit (MODEL.md §1, §7): in pure slip
// (κ = 0) the mirrored point (−λ, −γ) gives −F_y and −M_z, and the same F_x.

#include <gtest/gtest.h>

#include <cmath>

#include "io/units.hpp"
#include "support/shipped_tyres.hpp"
#include "tyre/magic_formula.hpp"

namespace steadyturn::test {
namespace {

// Every term is odd or even in (λ, γ) by construction, so mirrored values
// agree to rounding: a few ulps of the largest intermediate, well below this
// fraction of the peak force (resp. the force × crown radius for M_z).
constexpr double kMirrorRelTol = 1e-12;

class MagicFormulaSymmetry : public ::testing::TestWithParam<ShippedTyreCase> {};

TEST_P(MagicFormulaSymmetry, MirroredPointGivesNegatedLateralForceAndMoment) {
    const tyre::MagicFormulaParams p = load_shipped_tyre(GetParam().file).magic;
    for (const double load : GetParam().loads_N) {
        const double force_scale = tyre::mf_lateral_peak_Dy(p, load, 0.0);
        const double moment_scale = force_scale * p.R0_m;
        for (int s = -15; s <= 15; ++s) {        // slip −15°..15°, 1° apart
            for (int g = -10; g <= 10; ++g) {    // camber −50°..50°, 5° apart
                const double slip = io::deg_to_rad(s);
                const double camber = io::deg_to_rad(5.0 * g);
                const tyre::TyreForces<double> f = tyre::magic_formula(p, slip, camber, load, 0.0);
                const tyre::TyreForces<double> m = tyre::magic_formula(p, -slip, -camber, load, 0.0);
                EXPECT_NEAR(m.Fy_N, -f.Fy_N, kMirrorRelTol * force_scale) << load << " " << s << " " << g;
                EXPECT_NEAR(m.Mz_Nm, -f.Mz_Nm, kMirrorRelTol * moment_scale) << load << " " << s << " " << g;
                EXPECT_EQ(m.Fx_N, f.Fx_N);
            }
        }
    }
}

TEST_P(MagicFormulaSymmetry, SignsFollowModelSection1) {
    // Positive slip and positive camber push into the turn; the trail part of
    // M_z aligns (negative for positive F at zero camber); the residual part
    // steers into the lean (positive for positive camber at zero slip).
    const tyre::MagicFormulaParams p = load_shipped_tyre(GetParam().file).magic;
    const double load = GetParam().loads_N[1];
    const double small = io::deg_to_rad(2.0);
    const double lean = io::deg_to_rad(30.0);
    EXPECT_GT(tyre::magic_formula(p, small, 0.0, load, 0.0).Fy_N, 0.0);
    EXPECT_GT(tyre::magic_formula(p, 0.0, lean, load, 0.0).Fy_N, 0.0);
    EXPECT_LT(tyre::magic_formula(p, small, 0.0, load, 0.0).Mz_Nm, 0.0);
    EXPECT_GT(tyre::magic_formula(p, 0.0, lean, load, 0.0).Mz_Nm, 0.0);
    EXPECT_GT(tyre::magic_formula(p, 0.0, 0.0, load, 0.05).Fx_N, 0.0);  // κ > 0 drives
}

INSTANTIATE_TEST_SUITE_P(ShippedTyres, MagicFormulaSymmetry, ::testing::ValuesIn(kShippedMagicFormulaTyres),
                         [](const auto& info) { return shipped_case_name(info.param); });

}  // namespace
}  // namespace steadyturn::test
