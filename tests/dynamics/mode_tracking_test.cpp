// Following modes along a root locus by eigenvector continuity (MODEL.md
// §12, issue 9 item 3; solver/stability.hpp root_locus): the names of a
// speed do not depend on the locus' step, and the weave's eigenvalue is
// continuous through 5–6 m/s, where on the default bike at 45° roll and the
// GSX-R1000 upright the weave's real part falls by ~7 s⁻¹ and slow tyre-lag
// and capsize roots cross it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include "dynamics/relative_equilibrium.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/stability.hpp"
#include "support/files.hpp"
#include "support/reference_vehicles.hpp"

namespace steadyturn {
namespace {

using test::deg;

std::vector<double> speeds(double from, double to, double step) {
    std::vector<double> out;
    const int n = static_cast<int>(std::lround((to - from) / step));
    for (int k = 0; k <= n; ++k) out.push_back(from + k * step);
    return out;
}

std::complex<double> weave_at(const solver::StabilityPoint& p) {
    const dynamics::Mode* w = dynamics::find_mode(p.spectrum, "weave");
    EXPECT_NE(w, nullptr) << "no weave at " << p.point.speed_mps << " m/s";
    return w != nullptr ? w->eigenvalue : std::complex<double>(NAN, NAN);
}

struct LocusCase {
    const char* name;
    const char* bike;
    double roll_deg;
};

class ModeTracking : public ::testing::TestWithParam<LocusCase> {};

// The locus over 5–6 m/s at steps 1, 0.5 and 0.1 m/s (1 m/s: the README's
// `--speed 5:60:1m/s`): the weave at the common
// speeds is the same eigenvalue (to 1e-9 relative: the trims are the same
// solves, so the spectra agree to round-off), and along the 0.1 m/s locus
// the weave moves by less than its rate of change allows: each step's jump
// is below 3 × (its mean jump), i.e. no jump onto another root (the weave
// moves 0.4–1.1 s⁻¹ per 0.1 m/s here; the roots it could be confused with
// lie 1–5 s⁻¹ away).
TEST_P(ModeTracking, WeaveIsContinuousAndIndependentOfTheStep) {
    const vehicle::Vehicle v = io::load_vehicle_file(test::source_path(GetParam().bike)).vehicle;
    const double roll = deg(GetParam().roll_deg);
    const auto fine = solver::root_locus(v, roll, speeds(5.0, 6.0, 0.1), dynamics::Control::free);
    ASSERT_EQ(fine.size(), 11u);
    for (const double step : {1.0, 0.5}) {
        const auto coarse = solver::root_locus(v, roll, speeds(5.0, 6.0, step), dynamics::Control::free);
        const std::size_t every = static_cast<std::size_t>(std::lround(step / 0.1));
        for (std::size_t k = 0; k < coarse.size(); ++k) {
            const std::complex<double> a = weave_at(coarse[k]), b = weave_at(fine[every * k]);
            EXPECT_LT(std::abs(a - b), 1e-9 * std::abs(b))
                << "step " << step << ", at " << 5.0 + step * k << " m/s: " << a << " vs " << b;
        }
    }
    std::vector<double> jumps;
    for (std::size_t k = 1; k < fine.size(); ++k) jumps.push_back(std::abs(weave_at(fine[k]) - weave_at(fine[k - 1])));
    double mean = 0.0;
    for (double j : jumps) mean += j / static_cast<double>(jumps.size());
    for (std::size_t k = 0; k < jumps.size(); ++k) {
        EXPECT_LT(jumps[k], 3.0 * mean) << "weave jumps between " << 5.0 + 0.1 * k << " and " << 5.1 + 0.1 * k << " m/s";
    }
}

// A pair that splits into two real roots leaves one name per mode: the root
// matched one to one keeps the name, the extra one takes it with "_2"
// (docs/stability.md). The benchmark's weave is a pair above 0.684 m/s and
// two real roots below (Meijaard et al. 2007 Table 2; MODEL.md §12): named
// by the rules at 1 m/s, followed to 0.5 m/s.
TEST(ModeNames, SplitPairLeavesOneNamePerMode) {
    const vehicle::Vehicle bike = test::benchmark_bicycle();
    auto spectrum_at = [&](double speed_mps) {
        const dynamics::RelativeEquilibrium eq = dynamics::straight_running(bike, speed_mps, dynamics::Control::free);
        return dynamics::spectrum(eq.model, eq.state);
    };
    const dynamics::Spectrum above = spectrum_at(1.0);
    const dynamics::Mode* pair = dynamics::find_mode(above, "weave");
    ASSERT_NE(pair, nullptr);
    ASSERT_NE(pair->eigenvalue.imag(), 0.0);
    dynamics::Spectrum below = spectrum_at(0.5);
    dynamics::carry_names(above, below);
    std::vector<std::string> weave_roots;
    for (const dynamics::Mode& m : below.modes) {
        if (m.name.rfind("weave", 0) != 0) continue;
        EXPECT_EQ(m.eigenvalue.imag(), 0.0) << m.name;
        EXPECT_GT(m.eigenvalue.real(), 0.0) << m.name;  // both branches unstable at 0.5 m/s (Table 2)
        weave_roots.push_back(m.name);
    }
    std::sort(weave_roots.begin(), weave_roots.end());
    EXPECT_EQ(weave_roots, (std::vector<std::string>{"weave", "weave_2"}));
}

// Upright, the in-plane roots (forward speed, spins) decouple exactly from
// roll and steer, so their q is a ratio of round-off (components ~1e-17):
// they are never the castor, which MODEL.md §12 defines by its steer-to-roll
// ratio. On the GSX-R1000 at 5 m/s two such roots (−927 and −1021 s⁻¹) had
// q of 100–600 by round-off and one of them took the name.
TEST(ModeNames, InPlaneRootsAreNeverCastor) {
    const vehicle::Vehicle bike = io::load_vehicle_file(test::source_path("params/sel2004-gsxr1000.yaml")).vehicle;
    const dynamics::RelativeEquilibrium eq = dynamics::straight_running(bike, 5.0, dynamics::Control::free);
    const dynamics::Spectrum s = dynamics::spectrum(eq.model, eq.state);
    const dynamics::Mode* castor = dynamics::find_mode(s, "castor");
    ASSERT_NE(castor, nullptr);
    const dynamics::StateLayout& L = eq.model.layout;
    // Lateral, and steer-dominated as its name says (q > 6).
    EXPECT_GT(std::abs(castor->shape[L.at(dynamics::kSteer)]), 1e-3);
    EXPECT_GT(castor->steer_roll_ratio, dynamics::kSteerDominated);
}

// A mode the rules do not recognise at a locus' first point is named where
// they first do (dynamics::carry_names): on the default bike at 45° the pair
// that becomes the wobble is not steer-dominated at 5 m/s (7.5 Hz, q = 1.5),
// so continuity alone left it `oscillatory` along the whole locus, while a
// point of its own at 20 m/s names it `wobble`. The locus and the point must
// call the same eigenvalue the wobble (the same trim: equal to round-off).
TEST(ModeNames, LocusNamesTheWobbleAsAPointOfItsOwnDoes) {
    const vehicle::Vehicle v = io::load_vehicle_file(test::source_path("params/sport-touring-650.yaml")).vehicle;
    const double roll = deg(45.0);
    const auto locus = solver::root_locus(v, roll, speeds(5.0, 20.0, 1.0), dynamics::Control::free);
    solver::TrimTarget target;
    target.roll_rad = roll;
    target.speed_mps = 20.0;
    const solver::StabilityPoint point = solver::stability_at_trim(v, target, dynamics::Control::free);
    const dynamics::Mode* alone = dynamics::find_mode(point.spectrum, "wobble");
    ASSERT_NE(alone, nullptr);
    ASSERT_TRUE(locus.back().has_spectrum());
    const dynamics::Mode* along = dynamics::find_mode(locus.back().spectrum, "wobble");
    ASSERT_NE(along, nullptr) << "the 45° locus names no wobble at 20 m/s";
    EXPECT_LT(std::abs(along->eigenvalue - alone->eigenvalue), 1e-9 * std::abs(alone->eigenvalue));
}

INSTANTIATE_TEST_SUITE_P(Loci, ModeTracking,
                         ::testing::Values(LocusCase{"DefaultBikeAt45", "params/sport-touring-650.yaml", 45.0},
                                           LocusCase{"Gsxr1000Upright", "params/sel2004-gsxr1000.yaml", 0.0}),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace steadyturn
