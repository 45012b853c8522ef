// Two points of Sharp 2004 eqs. (7)-(13) for the 120/70 front tyre (Table II,
// middle row; Fz0 = 1100 N), worked independently of this code with
// /usr/bin/python3 (math module) and checked with `bc -l`; pure slip, κ = 0.
//
// Point A: Fz = 1100 N, λ = 2° = 0.0349065850398866 rad, γ = 0.
//   dfz   = (1100 − 1100)/1100                                   = 0
//   Dy    = 1100 · 1.3 · exp(0) / (1 + 0)                          = 1430
//   Ey    = pEy1 + pEy2·0 + pEy4·0·sgn(λ)                         = −1.2556
//   Kyα   = 22.841·1100·sin[2.1578·atan{1100/(2.5058·1100)}] / 1  = 18358.6898996292
//   By    = Kyα/(Cy·Dy) = 18358.69/(0.8327·1430)                  = 15.4176110064313
//   Kyγ   = (0.69677 − 0.03077·0)·1100                            = 766.447
//   Bγ    = Kyγ/(Cγ·Dy) = 766.447/(0.86765·1430)                   = 0.617734020719095
//   slip argument  By λ − Ey(By λ − atan(By λ))                   = 0.59399516468741
//   camber argument Bγ γ − Eγ(Bγ γ − atan(Bγ γ))                  = 0
//   Fy    = 1430·sin[0.8327·atan(0.59399516468741) + 0.86765·atan(0)]
//                                                                 = 617.259211107302 N
//
// Point B: Fz = 1500 N, λ = 1° = 0.0174532925199433 rad,
//          γ = 20° = 0.349065850398866 rad.
//   dfz   = (1500 − 1100)/1100                                    = 0.363636363636364
//   Dy    = 1500·1.3·exp(0·dfz)/(1 + 0·γ²)                        = 1950
//   Ey    = −1.2556 − 3.2068·γ² − 3.998·γ·(+1)                    = −3.04190412660347
//   Kyα   = 22.841·1100·sin[2.1578·atan{1500/((2.5058 − 0.08088 γ²)·1100)}]
//           / (1 − 0.22882 γ²)                                    = 22782.1824371411
//   By    = Kyα/(0.8327·1950)                                     = 14.0304677321786
//   Kyγ   = (0.69677 − 0.03077·dfz)·1500                          = 1028.37136363636
//   Bγ    = Kyγ/(0.86765·1950)                                    = 0.60781413020219
//   slip argument  By λ − Ey(By λ − atan(By λ))                   = 0.25925333071685
//   camber argument Bγ γ − Eγ(Bγ γ − atan(Bγ γ)), Eγ = −15.815    = 0.26119757815561
//   Fy    = 1950·sin[0.8327·atan(0.25925333071685) + 0.86765·atan(0.26119757815561)]
//                                                                 = 818.044116967384 N

#include <gtest/gtest.h>

#include "io/units.hpp"
#include "support/shipped_tyres.hpp"
#include "tyre/magic_formula.hpp"

namespace steadyturn::test {
namespace {

// The hand values carry 15 significant digits and were computed in another
// order of operations; 1e-12 relative covers both and still catches any
// wrong coefficient, sign or factor.
constexpr double kHandRelTol = 1e-12;

void expect_rel_near(double actual, double expected, const char* what) {
    EXPECT_NEAR(actual, expected, kHandRelTol * std::abs(expected)) << what;
}

TEST(MagicFormulaHandWorked, Front120_70AtNominalLoadTwoDegreesSlip) {
    const tyre::MagicFormulaParams p = load_shipped_tyre(kFrontTyreFile).magic;
    const double load = 1100.0;
    const double slip = io::deg_to_rad(2.0);
    EXPECT_EQ(tyre::mf_dfz(p, load), 0.0);
    expect_rel_near(tyre::mf_lateral_peak_Dy(p, load, 0.0), 1430.0, "Dy");
    expect_rel_near(tyre::mf_cornering_stiffness_Kya(p, load, 0.0), 18358.6898996292, "Kya");
    expect_rel_near(tyre::mf_lateral_By(p, load, 0.0), 15.4176110064313, "By");
    expect_rel_near(tyre::mf_camber_stiffness_Kyg(p, load), 766.447, "Kyg");
    expect_rel_near(tyre::mf_pure_Fy0(p, slip, 0.0, load), 617.259211107302, "Fy0");
    expect_rel_near(tyre::magic_formula(p, slip, 0.0, load, 0.0).Fy_N, 617.259211107302, "Fy");
}

TEST(MagicFormulaHandWorked, Front120_70At1500NOneDegreeSlipTwentyDegreesCamber) {
    const tyre::MagicFormulaParams p = load_shipped_tyre(kFrontTyreFile).magic;
    const double load = 1500.0;
    const double slip = io::deg_to_rad(1.0);
    const double camber = io::deg_to_rad(20.0);
    expect_rel_near(tyre::mf_dfz(p, load), 0.363636363636364, "dfz");
    expect_rel_near(tyre::mf_lateral_peak_Dy(p, load, camber), 1950.0, "Dy");
    expect_rel_near(tyre::mf_cornering_stiffness_Kya(p, load, camber), 22782.1824371411, "Kya");
    expect_rel_near(tyre::mf_lateral_By(p, load, camber), 14.0304677321786, "By");
    expect_rel_near(tyre::mf_camber_stiffness_Kyg(p, load), 1028.37136363636, "Kyg");
    expect_rel_near(tyre::mf_pure_Fy0(p, slip, camber, load), 818.044116967384, "Fy0");
    expect_rel_near(tyre::magic_formula(p, slip, camber, load, 0.0).Fy_N, 818.044116967384, "Fy");
}

}  // namespace
}  // namespace steadyturn::test
