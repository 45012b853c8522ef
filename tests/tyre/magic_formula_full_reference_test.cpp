// Eqs. (1)-(31) in full, at two combined-slip points and one pure-slip point of the 180/55 rear tyre,
// against an independent Python transcription of the seed's equations with
// MODEL.md §7's choices (tests/tyre/magic_formula_reference.py, which prints
// these numbers). This covers what the identities cannot: the aligning moment
// terms (17)-(22), the combined-slip losses (23)-(26) and λ_t, λ_r (30)-(31).
//
// Point A: λ = 3°, γ = 25°, Fz = 2000 N, κ = 0.05
//   Fx0 = 2103.46404149383   Fy0 = 1724.82951495025
//   λ_t = 0.126356016486383  λ_r = 0.121388902021893
//   M_zt = −15.3870245515499 M_zr = 19.2208742215948
//   Fx = 1714.25552882148    Fy = 1650.24777289294    Mz = 3.83384967004494
// Point B: λ = −2°, γ = −40°, Fz = 1200 N, κ = −0.08
//   Fx0 = −1528.47567147115  Fy0 = −1097.68493276731
//   λ_t = −0.135582597254071 λ_r = −0.132080717624348
//   M_zt = 3.94732466728799  M_zr = −13.233567983526
//   Fx = −1421.51817494023   Fy = −919.55756542307    Mz = −9.28624331623801
// Point C (pure slip, κ = 0, so λ_t = β and λ_r = β + S_Hr):
//          λ = 1°, γ = 30°, Fz = 1600 N
//   λ_t = 0.0174532925199433 λ_r = 0.00255795455172289
//   M_zt = −8.33553565572335 M_zr = 30.4516888116822
//   Fx = 0                   Fy = 877.867987951313    Mz = 22.1161531559589

#include <gtest/gtest.h>

#include "io/units.hpp"
#include "support/shipped_tyres.hpp"
#include "tyre/magic_formula.hpp"

namespace steadyturn::test {
namespace {

// 15 significant digits printed, other operation order: rounding only. Mz is
// a difference of two terms ~4 times larger, so its relative error can be
// that much larger.
constexpr double kForceRelTol = 1e-12;
constexpr double kMomentRelTol = 1e-11;

struct ReferencePoint {
    double slip_deg, camber_deg, load_N, kappa;
    double Fx_N, Fy_N, Mz_Nm;
};

TEST(MagicFormulaFullReference, Rear180_55MatchesIndependentTranscription) {
    const tyre::MagicFormulaParams p = load_shipped_tyre(kRearTyreFile).magic;
    const ReferencePoint points[] = {
        {3.0, 25.0, 2000.0, 0.05, 1714.25552882148, 1650.24777289294, 3.83384967004494},
        {-2.0, -40.0, 1200.0, -0.08, -1421.51817494023, -919.55756542307, -9.28624331623801},
        {1.0, 30.0, 1600.0, 0.0, 0.0, 877.867987951313, 22.1161531559589},
    };
    for (const ReferencePoint& r : points) {
        const tyre::TyreForces<double> f =
            tyre::magic_formula(p, io::deg_to_rad(r.slip_deg), io::deg_to_rad(r.camber_deg), r.load_N, r.kappa);
        EXPECT_NEAR(f.Fx_N, r.Fx_N, kForceRelTol * std::abs(r.Fx_N)) << r.slip_deg;
        EXPECT_NEAR(f.Fy_N, r.Fy_N, kForceRelTol * std::abs(r.Fy_N)) << r.slip_deg;
        EXPECT_NEAR(f.Mz_Nm, r.Mz_Nm, kMomentRelTol * std::abs(r.Mz_Nm)) << r.slip_deg;
    }
}

}  // namespace
}  // namespace steadyturn::test
