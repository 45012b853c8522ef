// `point --all` (solver/root_listing.hpp, issue 8 item 1): the roots found at
// one (φ, δ), the answer first, each other with why it is not the answer.
// References: the turns and drift roots of issue 8, found by an independent
// implementation of MODEL.md.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <string>

#include "support/default_bike.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/root_listing.hpp"
#include "support/csv_text.hpp"
#include "support/files.hpp"
#include "support/reference_vehicles.hpp"
#include "support/run_command.hpp"

namespace steadyturn {
namespace {

using solver::FoundRoot;
using solver::NotAnswer;
using solver::PointStatus;
using test::deg;

using test::default_bike;

const FoundRoot* root_near(const solver::RootListing& l, double speed_kmh, double tolerance_rel) {
    for (const FoundRoot& r : l.roots) {
        if (std::abs(3.6 * r.point.speed_mps / speed_kmh - 1.0) < tolerance_rel) return &r;
    }
    return nullptr;
}

// Every listed root solves MODEL.md §6 at exactly (φ, δ) and no two are the
// same root; the answer is `point`'s bit for bit.
void expect_a_listing_of_roots(const solver::RootListing& l, const vehicle::Vehicle& v, double roll, double steer) {
    const solver::PointResult p = solver::solve_point(v, roll, steer);
    ASSERT_EQ(l.answer.status, p.status);
    EXPECT_EQ(std::memcmp(l.answer.solution.data(), p.solution.data(), sizeof(double) * equilibrium::kSize), 0);
    EXPECT_EQ(l.answer.speed_mps, p.speed_mps);
    EXPECT_EQ(l.answer.steer_torque_Nm, p.steer_torque_Nm);
    ASSERT_FALSE(l.roots.empty());
    EXPECT_EQ(l.roots.front().why_not, NotAnswer::none);
    EXPECT_EQ(l.roots.front().point.speed_mps, p.speed_mps);
    for (std::size_t i = 0; i < l.roots.size(); ++i) {
        EXPECT_LT(l.roots[i].point.residual_norm, 1e-10) << "root " << i + 1;  // MODEL.md §6: solved
        EXPECT_LT(std::abs(l.roots[i].point.rear.slip_rad), deg(90.0));
        if (i > 0) {
            EXPECT_NE(l.roots[i].why_not, NotAnswer::none);
        }
        for (std::size_t j = 0; j < i; ++j) {
            EXPECT_GT((l.roots[i].point.solution - l.roots[j].point.solution).norm(), 1e-6) << i << " " << j;
        }
    }
}

// 20°/0.02°: the answer at 74.396 km/h (issue 8, 1e-5: quoted to 5
// figures); the drift root at 15.4 km/h with 67° of rear slip (quoted to 3
// and 2 figures: 0.5 %, 0.5°), admissible by MODEL.md §6 but met only from a
// large-slip start; the rigid guess's root with the front wheel lifted
// (issue 8: ~390 km/h, N_f < 0).
TEST(RootListing, TwentyDegreesAndTwoHundredthsHoldTheAnswerAndTheDriftRoot) {
    const vehicle::Vehicle v = default_bike();
    const solver::RootListing l = solver::list_roots(v, deg(20.0), deg(0.02));
    expect_a_listing_of_roots(l, v, deg(20.0), deg(0.02));
    ASSERT_EQ(l.answer.status, PointStatus::solved);
    EXPECT_NEAR(3.6 * l.answer.speed_mps / 74.396 - 1.0, 0.0, 1e-5);
    const FoundRoot* drift = root_near(l, 15.4, 5e-3);
    ASSERT_NE(drift, nullptr);
    EXPECT_NEAR(drift->point.rear.slip_rad, deg(67.0), deg(0.5));
    EXPECT_EQ(drift->point.status, PointStatus::solved) << "it passes MODEL.md §6's tests";
    EXPECT_EQ(drift->why_not, NotAnswer::off_principal_arc);
    EXPECT_EQ(drift->why_not_text(), "off_principal_arc");
    bool lifted = false;
    for (const FoundRoot& r : l.roots) {
        if (r.point.reason == solver::NoTurnReason::wheel_lift_front) {
            lifted = true;
            EXPECT_LT(r.point.front.load_N, 0.0);
            EXPECT_EQ(r.why_not_text(), "wheel_lift_front");
            EXPECT_EQ(r.found_by, solver::RootOrigin::rigid_guess);
        }
    }
    EXPECT_TRUE(lifted);
}

// 45.75°/2°: the answer at 45.8062 km/h (1e-5) and the drift root of the
// 0.02°-step map of issue 8: 20.28 km/h on 2.53 m with 32° of rear slip
// (quoted to 4, 3 and 2 figures).
TEST(RootListing, FortyFiveThreeQuartersAndTwoHoldTheAnswerAndTheDriftRoot) {
    const vehicle::Vehicle v = default_bike();
    const solver::RootListing l = solver::list_roots(v, deg(45.75), deg(2.0));
    expect_a_listing_of_roots(l, v, deg(45.75), deg(2.0));
    EXPECT_NEAR(3.6 * l.answer.speed_mps / 45.8062 - 1.0, 0.0, 1e-5);
    const FoundRoot* drift = root_near(l, 20.28, 5e-4);
    ASSERT_NE(drift, nullptr);
    EXPECT_NEAR(drift->point.radius_m, 2.53, 0.005);
    EXPECT_NEAR(drift->point.rear.slip_rad, deg(32.0), deg(0.5));
    EXPECT_NE(drift->why_not, NotAnswer::none);
}

// The command: JSON holds `point`'s own object unchanged, CSV one row per
// root with the answer first, the table both.
TEST(PointAllCli, AnswerIsPointsOwnInEveryFormat) {
    const auto point = test::run_command({STEADYTURN_BINARY, "point", "--roll", "45.75", "--steer", "2", "--format", "json"});
    ASSERT_EQ(point.exit_code, 0) << point.err;
    const auto all =
        test::run_command({STEADYTURN_BINARY, "point", "--roll", "45.75", "--steer", "2", "--all", "--format", "json"});
    ASSERT_EQ(all.exit_code, 0) << all.err;
    // The point's object, indented one level, is the "point" member.
    std::string indented = "  ";
    for (std::size_t i = 0; i + 1 < point.out.size(); ++i) {
        indented += point.out[i];
        if (point.out[i] == '\n') indented += "  ";
    }
    EXPECT_NE(all.out.find("\"point\": " + indented.substr(2)), std::string::npos) << all.out;
    EXPECT_NE(all.out.find("\"why_not_answer\": \"\""), std::string::npos);

    const auto csv =
        test::run_command({STEADYTURN_BINARY, "point", "--roll", "45.75", "--steer", "2", "--all", "--format", "csv"});
    ASSERT_EQ(csv.exit_code, 0) << csv.err;
    const auto rows = test::csv_rows(csv.out);
    ASSERT_GE(rows.size(), 2u);
    EXPECT_EQ(rows.front().at("answer"), "yes");
    EXPECT_EQ(rows.front().at("found_by"), "principal_arc");
    const auto single = test::csv_rows(
        test::run_command({STEADYTURN_BINARY, "point", "--roll", "45.75", "--steer", "2", "--format", "csv"}).out);
    EXPECT_EQ(rows.front().at("speed_kmh"), single.front().at("speed_kmh"));
    for (std::size_t i = 1; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i].at("answer"), "no");
        EXPECT_FALSE(rows[i].at("why_not_answer").empty());
    }
    const auto table = test::run_command({STEADYTURN_BINARY, "point", "--roll", "45.75", "--steer", "2", "--all"});
    ASSERT_EQ(table.exit_code, 0) << table.err;
    EXPECT_NE(table.out.find("not a proof that there are no others"), std::string::npos);
    EXPECT_NE(table.out.find("off_principal_arc"), std::string::npos);
}

}  // namespace
}  // namespace steadyturn
