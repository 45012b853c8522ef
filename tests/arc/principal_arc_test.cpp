// The principal arc (MODEL.md §6 "Which root", solver/principal_arc.hpp):
// every command reports the same root for the same (φ, δ) whatever the
// route; the turns an independent solver's fine continuation finds; the
// reasons where the arc does not cross; roll × speed maps that `point` gives
// back.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "support/default_bike.hpp"
#include "io/tyre_loader.hpp"
#include "io/vehicle_loader.hpp"
#include "equilibrium/residual.hpp"
#include "equilibrium/speed_gradient.hpp"
#include "equilibrium/tyre_law_derivatives.hpp"
#include "solver/arc_point.hpp"
#include "vehicle/configuration.hpp"
#include "solver/map_solver.hpp"
#include "solver/point_solver.hpp"
#include "solver/speed_newton.hpp"
#include "solver/trim.hpp"
#include "support/files.hpp"
#include "support/point_compare.hpp"
#include "support/reference_vehicles.hpp"
#include "support/shipped_tyres.hpp"

namespace steadyturn {
namespace {

using solver::MapGrid;
using solver::NoTurnReason;
using solver::PointResult;
using solver::kNaN;
using solver::PointStatus;
using test::deg;

using test::default_bike;

// The default bike with the Sharp 2004 160/70 (one tyre for both wheels in
// the seed's own study) on both wheels: another tyre, another arc.
vehicle::Vehicle bike_on_160_70() {
    vehicle::Vehicle v = default_bike();
    const tyre::Tyre t = io::load_tyre_file(test::source_path(test::kTyre16070File));
    v.rear_wheel.tyre = t;
    v.front_wheel.tyre = t;
    return v;
}

// start, start + step, ... end, each computed from its index (no drift).
std::vector<double> range_rad(double start_deg, double end_deg, double step_deg) {
    std::vector<double> values;
    const int count = static_cast<int>(std::lround((end_deg - start_deg) / step_deg)) + 1;
    for (int k = 0; k < count; ++k) values.push_back(deg(start_deg + k * step_deg));
    return values;
}

// Index of the steer value equal to `steer_rad` (to 1e-12 rad: the grids'
// values are computed from their indices, so common points agree to ulps).
std::size_t column_of(const std::vector<double>& values, double steer_rad) {
    for (std::size_t j = 0; j < values.size(); ++j) {
        if (std::abs(values[j] - steer_rad) < 1e-12) return j;
    }
    ADD_FAILURE() << "steer " << steer_rad << " not on the grid";
    return 0;
}

void expect_same_status(const PointResult& a, const PointResult& b, const std::string& where) {
    EXPECT_EQ(solver::to_string(a.status), solver::to_string(b.status)) << where;
    EXPECT_EQ(solver::to_string(a.reason), solver::to_string(b.reason)) << where;
}

struct BikeCase {
    const char* name;
    vehicle::Vehicle (*make)();
};

class CrossCommandAgreement : public ::testing::TestWithParam<BikeCase> {};

// `point`, `map` at steer steps 0.5°, 0.1° and 0.02° on 1 and 2 threads and
// `trim` agree on status and numbers at every common point of roll 4–56° ×
// steer −3…8°. Before the arc, the 0.5° and 0.02° maps disagreed at 66 of
// these 322 points on the default bike. The grid: roll every 4° (14 rows) and
// the full 0.02° steer rows (551 points each) cost about 0.3 s a map, since
// each row's arc is traced once; `point` at all 322 common points about as
// much; trims (each a scan of ~15 rolls, an arc apiece) only at every third
// roll × the steers −3, −1, 0, 2, 5, 8 (30 points: both signs of steer, zero,
// the ends). 1e-9: each is polished to ‖r‖ < 1e-13 from its own start, so
// they differ at ~1e-12 relative, and the trim's errors are below 1e-10.
TEST_P(CrossCommandAgreement, PointMapAndTrimGiveTheSameTurn) {
    const vehicle::Vehicle v = GetParam().make();
    const std::vector<double> roll = range_rad(4.0, 56.0, 4.0);
    const std::vector<double> steps_deg{0.5, 0.1, 0.02};
    std::vector<std::vector<PointResult>> maps;
    std::vector<MapGrid> grids;
    for (const double step : steps_deg) {
        const MapGrid grid = MapGrid::roll_by_steer(roll, range_rad(-3.0, 8.0, step));
        for (const unsigned threads : {1u, 2u}) {
            solver::MapOptions options;
            options.threads = threads;
            maps.push_back(solver::solve_map(v, grid, options));
            grids.push_back(grid);
        }
    }
    const MapGrid& common = grids.front();
    const auto scale = test::zero_scales(maps.back());
    int solved = 0, trims = 0, first_crossings = 0;
    for (std::size_t i = 0; i < roll.size(); ++i) {
        for (std::size_t j = 0; j < common.steer_rad.size(); ++j) {
            const double steer = common.steer_rad[j];
            const std::string where = std::to_string(roll[i]) + " rad roll, " + std::to_string(steer) + " rad steer";
            const PointResult p = solver::solve_point(v, roll[i], steer);
            EXPECT_NE(p.status, PointStatus::not_converged) << where;
            for (std::size_t m = 0; m < maps.size(); ++m) {
                const PointResult& q = maps[m][grids[m].index(i, column_of(grids[m].steer_rad, steer))];
                expect_same_status(p, q, where + ", map " + std::to_string(m));
                if (p.status == PointStatus::solved && q.status == PointStatus::solved) {
                    test::expect_same_point(p, q, 1e-9, scale);
                }
            }
            if (p.status != PointStatus::solved) continue;
            ++solved;
            const bool trimmed_here = i % 3 == 0 && (std::abs(steer - deg(-3.0)) < 1e-12 ||
                                                     std::abs(steer - deg(-1.0)) < 1e-12 || steer == 0.0 ||
                                                     std::abs(steer - deg(2.0)) < 1e-12 ||
                                                     std::abs(steer - deg(5.0)) < 1e-12 ||
                                                     std::abs(steer - deg(8.0)) < 1e-12);
            if (!trimmed_here) continue;
            ++trims;
            solver::TrimTarget target;
            target.speed_mps = p.speed_mps;
            target.radius_m = p.radius_m;
            const solver::TrimResult t = solver::trim(v, target);
            ASSERT_EQ(t.status, solver::TrimStatus::trimmed) << where << ": " << t.reason;
            // The trim is a turn of `point`: its (φ, δ) gives back V and R.
            const PointResult back = solver::solve_point(v, t.point.roll_rad, t.point.steer_rad);
            ASSERT_EQ(back.status, PointStatus::solved) << where;
            EXPECT_NEAR(back.speed_mps / p.speed_mps - 1.0, 0.0, 1e-9) << where;
            EXPECT_NEAR(back.radius_m / p.radius_m - 1.0, 0.0, 1e-9) << where;
            // And it is the smallest |φ| with that V and R (issue 8 item 1):
            // never a larger roll than this turn's; at the same roll, this
            // very steer. A smaller roll is a turn past its arc's speed
            // maximum (on the 160/70 pair 52°/−1° gives 50.4°/−4.3°).
            EXPECT_LE(std::abs(t.point.roll_rad), std::abs(roll[i]) * (1.0 + 1e-9)) << where;
            if (std::abs(t.point.roll_rad / roll[i] - 1.0) > 1e-9) continue;
            ++first_crossings;
            EXPECT_NEAR(t.point.steer_rad - steer, 0.0, 1e-9 * std::max(std::abs(steer), deg(1.0))) << where;
        }
    }
    EXPECT_GE(first_crossings, 25);
    EXPECT_GT(solved, 250) << "most of the 322 points have a turn";
    EXPECT_EQ(trims, 30);
}

INSTANTIATE_TEST_SUITE_P(Bikes, CrossCommandAgreement,
                         ::testing::Values(BikeCase{"DefaultBike", default_bike},
                                           BikeCase{"Sharp160_70BothWheels", bike_on_160_70}),
                         [](const auto& info) { return std::string(info.param.name); });

// Turns found by an independent implementation of MODEL.md continuing in
// small steer steps along the same arc (issue 8); 1e-5 relative: they are
// quoted to 6–7 significant figures. The drift roots beside the last two
// (27.4 and 20.3 km/h at 54°/2°, 20.28 km/h at 45.75°/2° with 32° of rear
// slip) are not the answer.
TEST(PrincipalArc, TurnsOfAnIndependentFineContinuation) {
    const vehicle::Vehicle v = default_bike();
    struct Case {
        double roll_deg, steer_deg, speed_kmh, radius_m;
    };
    for (const Case& c : {Case{55.641395, -2.9372, 318.198, 746.46}, Case{20.0, 0.02, 74.396, kNaN},
                          Case{45.75, 2.0, 45.8062, kNaN}, Case{54.0, 2.0, 46.6268, kNaN}}) {
        const PointResult p = solver::solve_point(v, deg(c.roll_deg), deg(c.steer_deg));
        ASSERT_EQ(p.status, PointStatus::solved) << c.roll_deg << " " << c.steer_deg;
        EXPECT_NEAR(3.6 * p.speed_mps / c.speed_kmh - 1.0, 0.0, 1e-5) << c.roll_deg << " " << c.steer_deg;
        if (std::isfinite(c.radius_m)) {
            EXPECT_NEAR(p.radius_m / c.radius_m - 1.0, 0.0, 1e-5);
        }
        EXPECT_LT(std::abs(p.rear.slip_rad), deg(10.0)) << "a small-slip turn, not a drift root";
    }
}

// Rows over roll 44:56:0.25, where the arc bends most (speed maximum near
// −3° at 56°), agree between steer steps 0.5° and 0.02° at every common
// point; 49 rows of 551 points is about a second.
TEST(PrincipalArc, HighRollMapsAgreeBetweenSteerSteps) {
    const vehicle::Vehicle v = default_bike();
    const std::vector<double> roll = range_rad(44.0, 56.0, 0.25);
    const MapGrid coarse = MapGrid::roll_by_steer(roll, range_rad(-3.0, 8.0, 0.5));
    const MapGrid fine = MapGrid::roll_by_steer(roll, range_rad(-3.0, 8.0, 0.02));
    const auto a = solver::solve_map(v, coarse);
    const auto b = solver::solve_map(v, fine);
    const auto scale = test::zero_scales(a);
    for (std::size_t i = 0; i < roll.size(); ++i) {
        for (std::size_t j = 0; j < coarse.steer_rad.size(); ++j) {
            const PointResult& p = a[coarse.index(i, j)];
            const PointResult& q = b[fine.index(i, column_of(fine.steer_rad, coarse.steer_rad[j]))];
            const std::string where = std::to_string(roll[i]) + " " + std::to_string(coarse.steer_rad[j]);
            expect_same_status(p, q, where);
            EXPECT_NE(p.status, PointStatus::not_converged) << where;
            if (p.status == PointStatus::solved && q.status == PointStatus::solved) {
                test::expect_same_point(p, q, 1e-9, scale);
            }
        }
    }
}

// Beyond grip: at 58.5° no steer has a steady turn, and the evidence is the
// rear tyre's grip margin (MODEL.md §6: the force needed exceeds the peak at
// every slip, with every other equation satisfied), not a failed Newton
// (before: omega_squared_nonpositive or not_converged). Trims at 1.46 g
// (20 m/s on 28 m) and 1.53 g (15 m/s on 15 m) are out of reach for the same
// reason.
TEST(PrincipalArc, BeyondGripIsSaturationWithEvidence) {
    const vehicle::Vehicle v = default_bike();
    const PointResult p = solver::solve_point(v, deg(58.5), deg(1.0));
    EXPECT_EQ(p.status, PointStatus::no_steady_turn);
    EXPECT_EQ(p.reason, NoTurnReason::tyre_saturated_rear);
    for (const auto& [speed, radius] : {std::pair{20.0, 28.0}, std::pair{15.0, 15.0}}) {
        solver::TrimTarget target;
        target.speed_mps = speed;
        target.radius_m = radius;
        const solver::TrimResult t = solver::trim(v, target);
        EXPECT_EQ(t.status, solver::TrimStatus::no_trim) << speed << " m/s on " << radius << " m";
        EXPECT_TRUE(t.reason == "tyre_saturated_rear" || t.reason == "tyre_saturated_front")
            << speed << " m/s on " << radius << " m: " << t.reason;
    }
}

// A roll × speed map over roll 5–55° × speed 20–250 km/h: every point is
// solved or carries a reason (never not_converged), and each solved point,
// fed back to `point` at its roll and steer, gives back its speed and radius
// (1e-9: both are polished to round-off; the speed point's own tolerance is
// 1e-12). Every 5° of roll and 10 km/h: 11 × 24 points.
TEST(PrincipalArc, RollSpeedMapIsGivenBackByPoint) {
    const vehicle::Vehicle v = default_bike();
    MapGrid grid;
    grid.axis = solver::MapAxis::speed;
    grid.roll_rad = range_rad(5.0, 55.0, 5.0);
    for (double kmh = 20.0; kmh <= 250.0 + 1e-9; kmh += 10.0) grid.speed_mps.push_back(kmh / 3.6);
    const auto map = solver::solve_map(v, grid);
    int solved = 0;
    for (std::size_t i = 0; i < grid.roll_rad.size(); ++i) {
        for (std::size_t j = 0; j < grid.speed_mps.size(); ++j) {
            const PointResult& p = map[grid.index(i, j)];
            const std::string where = std::to_string(grid.roll_rad[i]) + " rad, " + std::to_string(grid.speed_mps[j]);
            EXPECT_EQ(p.roll_rad, grid.roll_rad[i]) << where;
            if (p.status != PointStatus::solved) {
                EXPECT_EQ(p.status, PointStatus::no_steady_turn) << where;
                EXPECT_NE(p.reason, NoTurnReason::none) << where;
                continue;
            }
            ++solved;
            EXPECT_NEAR(p.speed_mps / grid.speed_mps[j] - 1.0, 0.0, 1e-12) << where;
            const PointResult back = solver::solve_point(v, p.roll_rad, p.steer_rad);
            ASSERT_EQ(back.status, PointStatus::solved) << where;
            EXPECT_NEAR(back.speed_mps / p.speed_mps - 1.0, 0.0, 1e-9) << where;
            EXPECT_NEAR(back.radius_m / p.radius_m - 1.0, 0.0, 1e-9) << where;
        }
    }
    EXPECT_GT(solved, 200);
}

}  // namespace
}  // namespace steadyturn

namespace steadyturn {
namespace {

// A speed point is first solved by Newton on (x, δ) with the speed equation
// (solver/speed_newton.hpp) and kept only when its root is the arc's point
// at its δ; the regula falsi of solves at fixed δ is the route it replaces.
// Both give the same turn at every point of roll × speed rows crossing the
// countersteer region, the speed maximum at 56° (above it:
// speed_above_arc_maximum) and a left-hand roll: the same status and reason
// and numbers within 1e-9 (each meets |V/V* − 1| < 1e-12, so the two differ
// by ~1e-12; 1e-9 is the cross-command tolerance). 4 rows × 33 speeds, each
// route once as a map (Lagrange starts, carried Jacobians) and the Newton
// route once more point by point (interpolant starts).
TEST(PrincipalArc, SpeedNewtonGivesTheRegulaFalsiTurn) {
    const vehicle::Vehicle v = default_bike();
    MapGrid grid;
    grid.axis = solver::MapAxis::speed;
    grid.roll_rad = {deg(10.0), deg(35.0), deg(56.0), deg(-45.0)};
    for (double kmh = 10.0; kmh <= 330.0 + 1e-9; kmh += 10.0) grid.speed_mps.push_back(kmh / 3.6);
    solver::MapOptions newton, regula_falsi;
    regula_falsi.point.speed_newton = false;
    const auto a = solver::solve_map(v, grid, newton);
    const auto b = solver::solve_map(v, grid, regula_falsi);
    const auto scale = test::zero_scales(b);
    int solved = 0, above_maximum = 0;
    // Effort of the point solves alone, on arcs traced beforehand.
    int newton_evaluations = 0, regula_falsi_evaluations = 0;
    solver::PointOptions regula_falsi_point;
    regula_falsi_point.speed_newton = false;
    for (std::size_t i = 0; i < grid.roll_rad.size(); ++i) {
        solver::PrincipalArc arc(v, grid.roll_rad[i]);
        arc.cover_speed(grid.speed_mps.front());
        arc.cover_speed(grid.speed_mps.back());
        for (std::size_t j = 0; j < grid.speed_mps.size(); ++j) {
            const PointResult& p = a[grid.index(i, j)];
            const PointResult& q = b[grid.index(i, j)];
            const PointResult alone = solver::solve_speed_on_arc(v, arc, grid.speed_mps[j], {});
            newton_evaluations += alone.residual_evaluations;
            regula_falsi_evaluations +=
                solver::solve_speed_on_arc(v, arc, grid.speed_mps[j], regula_falsi_point).residual_evaluations;
            const std::string where = std::to_string(grid.roll_rad[i]) + " rad, " + std::to_string(grid.speed_mps[j]);
            expect_same_status(p, q, where);
            expect_same_status(alone, q, where);
            above_maximum += q.reason == NoTurnReason::speed_above_arc_maximum;
            if (q.status != PointStatus::solved) continue;
            ++solved;
            EXPECT_NEAR(p.speed_mps / grid.speed_mps[j] - 1.0, 0.0, 1e-12) << where;
            test::expect_same_point(p, q, 1e-9, scale);
            test::expect_same_point(alone, q, 1e-9, scale);
        }
    }
    EXPECT_GT(solved, 100);
    EXPECT_GT(above_maximum, 0);
    // The Newton route is the one taken (the regula falsi needs ~6 solves a
    // point): an upper bound on its effort, half the other's.
    EXPECT_LT(2 * newton_evaluations, regula_falsi_evaluations);
}

// The speed Newton's root is solved at its δ from the configuration its
// last residual was evaluated with (SpeedNewtonResult::configuration,
// solver::solve_point_in): that residual already met the stopping test, so
// Newton at fixed δ takes no step (zero iterations, one residual), and the
// turn is solve_point's from the same start, which forms its own pitch root
// (1e-12: both are polished to ‖r‖ < 1e-13). At 10°, 35° and 50° of roll and
// 30–150 km/h, each from the arc's interpolant at the crossing of the node
// speeds, as a map row's first point is.
TEST(PrincipalArc, SpeedNewtonRootIsSolvedWhereItWasEvaluated) {
    const vehicle::Vehicle v = default_bike();
    int checked = 0;
    for (const double roll_deg : {10.0, 35.0, 50.0}) {
        solver::PrincipalArc arc(v, deg(roll_deg));
        for (double kmh = 30.0; kmh <= 150.0 + 1e-9; kmh += 20.0) {
            const double speed = kmh / 3.6;
            arc.cover_speed(speed);
            std::size_t segment = arc.size();
            for (std::size_t i = 0; i + 1 < arc.size(); ++i) {
                if (arc.node(i).speed_mps < speed && arc.node(i + 1).speed_mps >= speed) {
                    segment = i;
                    break;
                }
            }
            if (segment == arc.size()) continue;
            const solver::ArcNode& a = arc.node(segment);
            const solver::ArcNode& b = arc.node(segment + 1);
            solver::ArcVector start = arc.between(segment, (speed - a.speed_mps) / (b.speed_mps - a.speed_mps));
            start.head<equilibrium::kSize>() = arc.unknowns(start);
            solver::ArcMatrix inverse = solver::ArcMatrix::Constant(kNaN);
            const solver::SpeedNewtonResult s =
                solver::solve_speed_newton(v, arc.geometry(), speed, start, a.pitch_rad, solver::ArcOptions{}, inverse);
            const std::string where = std::to_string(roll_deg) + " deg, " + std::to_string(kmh) + " km/h";
            ASSERT_TRUE(s.converged) << where;
            ASSERT_TRUE(s.configuration.has_value()) << where;
            const double steer = s.z[equilibrium::kSize];
            EXPECT_EQ(s.configuration->steer_rad, steer) << where;
            const equilibrium::State x = s.z.head<equilibrium::kSize>();
            const PointResult in = solver::solve_point_in(v, *s.configuration, {}, x, nullptr);
            const PointResult fresh = solver::solve_point(v, arc.roll_rad(), steer, {}, &x);
            ASSERT_EQ(in.status, PointStatus::solved) << where;
            ASSERT_EQ(fresh.status, PointStatus::solved) << where;
            EXPECT_EQ(in.pitch_rad, s.configuration->pitch_rad) << where;  // the geometry is the one given
            EXPECT_EQ(in.iterations, 0) << where;
            EXPECT_EQ(in.residual_evaluations, 1) << where;
            EXPECT_NEAR(in.speed_mps / speed - 1.0, 0.0, 1e-12) << where;
            EXPECT_NEAR(in.speed_mps / fresh.speed_mps - 1.0, 0.0, 1e-12) << where;
            EXPECT_NEAR(in.radius_m / fresh.radius_m - 1.0, 0.0, 1e-12) << where;
            EXPECT_NEAR(in.steer_torque_Nm, fresh.steer_torque_Nm, 1e-12 * std::abs(fresh.steer_torque_Nm) + 1e-12)
                << where;
            ++checked;
        }
    }
    EXPECT_GE(checked, 15);
}

// Each node keeps the inverse of the corrector's matrix A = [∂r/∂x·S,
// ∂r/∂δ; t̂ᵀ] with its own unit tangent t̂ as the last row, formed from the
// tangent solve's inverse by Sherman and Morrison's update
// (PrincipalArc::finish_node). Rebuilt from the node's ∂r/∂x, its tangent
// (∂r/∂δ = −∂r/∂x·S t̂ₓ / t̂_δ, since the tangent is A's null direction) and
// the arc's scales, A⁻¹A is the identity to 1e-9 (the matrices' entries span
// 1e-3–1e3, so their products lose up to six of sixteen digits), and A⁻¹e₁₂
// is t̂ itself. Every node of the arcs at 10°, 35° and 55°, 5–300 km/h.
// The arcs at 10°, 35° and 55° of roll, traced over 5–300 km/h.
// ∂r/∂x at an arc node, linearised afresh (the node keeps only inverses).
equilibrium::Jacobian jacobian_at(const vehicle::Vehicle& v, const solver::PrincipalArc& arc,
                                  const solver::ArcNode& n) {
    const auto c = vehicle::configure(v, arc.roll_rad(), n.steer_rad, n.pitch_rad);
    if (!c) return equilibrium::Jacobian::Constant(kNaN);
    equilibrium::State r;
    equilibrium::Jacobian J;
    equilibrium::linearise(v, *c, n.x, equilibrium::TyreLaws::vehicle, r, J);
    return J;
}

std::vector<solver::PrincipalArc> arcs_over_5_to_300_kmh(const vehicle::Vehicle& v) {
    std::vector<solver::PrincipalArc> arcs;
    for (const double roll_deg : {10.0, 35.0, 55.0}) {
        arcs.emplace_back(v, deg(roll_deg));
        arcs.back().cover_speed(5.0 / 3.6);
        arcs.back().cover_speed(300.0 / 3.6);
    }
    return arcs;
}

TEST(PrincipalArc, NodesKeepTheInverseOfTheirCorrectorMatrix) {
    const vehicle::Vehicle v = default_bike();
    int nodes = 0;
    for (const solver::PrincipalArc& arc : arcs_over_5_to_300_kmh(v)) {
        const double roll_deg = arc.roll_rad() * 180.0 / std::numbers::pi;
        const equilibrium::State scale = arc.unknowns(solver::ArcVector::Ones());
        for (std::size_t i = 0; i < arc.size(); ++i) {
            const solver::ArcNode& n = arc.node(i);
            if (std::abs(n.tangent[equilibrium::kSize]) < 1e-3) continue;  // ∂r/∂δ not recoverable so
            const equilibrium::Jacobian scaled = jacobian_at(v, arc, n) * scale.asDiagonal();
            solver::ArcMatrix A;
            A.topLeftCorner<equilibrium::kSize, equilibrium::kSize>() = scaled;
            A.topRightCorner<equilibrium::kSize, 1>() =
                -scaled * n.tangent.head<equilibrium::kSize>() / n.tangent[equilibrium::kSize];
            A.bottomRows<1>() = n.tangent.transpose();
            const std::string where = std::to_string(roll_deg) + " deg, node " + std::to_string(i);
            EXPECT_LT((n.augmented_inverse * A - solver::ArcMatrix::Identity()).cwiseAbs().maxCoeff(), 1e-9) << where;
            EXPECT_LT((n.augmented_inverse.col(equilibrium::kSize) - n.tangent).norm(), 1e-12) << where;
            ++nodes;
        }
    }
    EXPECT_GT(nodes, 30);
}

// The first crossing of a steer is a θ where the arc's Hermite δ(θ) meets
// it to round-off, on the first segment whose nodes bracket it: at 20
// steers inside every segment of the arcs at 10°, 35° and 55°, 5–300 km/h,
// |δ(θ) − δ| ≤ 1e-15 rad. Newton's step with the wrong sign falls back to
// bisection and meets it only to ~1e-10 rad; a crossing on a later segment
// fails the index.
TEST(PrincipalArc, FirstCrossingMeetsTheSteer) {
    const vehicle::Vehicle v = default_bike();
    int crossings = 0;
    for (const solver::PrincipalArc& arc : arcs_over_5_to_300_kmh(v)) {
        const double sense = arc.roll_rad() > 0.0 ? 1.0 : -1.0;
        for (std::size_t i = 0; i + 1 < arc.size(); ++i) {
            const double a = arc.node(i).steer_rad, b = arc.node(i + 1).steer_rad;
            if (!(sense * b < sense * a)) continue;  // the fold's segment, if any, is sampled instead
            // The first segment to reach δ along the arc (δ falls, in the roll's sense).
            for (int k = 1; k < 20; ++k) {
                const double steer = a + (b - a) * k / 20.0;
                std::size_t first = 0;
                while (sense * arc.node(first + 1).steer_rad > sense * steer) ++first;
                const auto crossing = arc.first_crossing(steer);
                ASSERT_TRUE(crossing);
                EXPECT_EQ(crossing->first, first);
                const double length = (arc.node(first + 1).y - arc.node(first).y).norm();
                EXPECT_LE(std::abs(arc.steer_between(crossing->first, crossing->second, length) - steer), 1e-15)
                    << arc.roll_rad() << " rad, segment " << i << ", k " << k;
                ++crossings;
            }
        }
    }
    EXPECT_GT(crossings, 500);
}

// A node's (∂r/∂x)⁻¹ comes from its corrector inverse A⁻¹ by block
// inversion (A's leading block is ∂r/∂x·S): against ∂r/∂x linearised afresh
// at every node of the arcs at 10°, 35° and 55°, 5–300 km/h, in the scaled
// coordinates, S⁻¹ J⁻¹ J S = I to 1e-8. Leaving out the q rᵀ/s correction
// or the scaling by S fails it.
TEST(PrincipalArc, NodeInverseJacobianInvertsTheJacobian) {
    const vehicle::Vehicle v = default_bike();
    int nodes = 0;
    for (solver::PrincipalArc& arc : arcs_over_5_to_300_kmh(v)) {
        const double roll_deg = arc.roll_rad() * 180.0 / std::numbers::pi;
        const equilibrium::State scale = arc.unknowns(solver::ArcVector::Ones());
        for (std::size_t i = 0; i < arc.size(); ++i) {
            const equilibrium::Jacobian J = jacobian_at(v, arc, arc.node(i));
            const equilibrium::Jacobian error = scale.cwiseInverse().asDiagonal() * arc.inverse_jacobian(i) * J *
                                                    scale.asDiagonal() -
                                                equilibrium::Jacobian::Identity();
            EXPECT_LT(error.cwiseAbs().maxCoeff(), 1e-8) << roll_deg << " deg, node " << i;
            ++nodes;
        }
    }
    EXPECT_GT(nodes, 30);
}

// The speed points' Newton matrix B = [∂r/∂x, ∂r/∂δ; ∂V/∂(x, δ)/V*]
// (solver/speed_newton.hpp) has its inverse at each node from the
// corrector's A⁻¹ by Sherman and Morrison (PrincipalArc::speed_inverse).
// Two checks at every node of the arcs at 10°, 35° and 55°, 5–300 km/h, at
// the node's own speed:
//  - the node's speed gradient against another route: ∂V/∂Ω² = V / (2Ω²)
//    (V = √Ω² R), Richardson's central differences in λ_r, λ_f instead of
//    AutoDiff, and the forward difference in δ through the pitch root that
//    the matrix defines: to 1e-6 of the gradient's size;
//  - B rebuilt from the node's ∂r/∂x and gradient and the forward
//    difference ∂r/∂δ: in the arc's scaled coordinates speed_inverse · B
//    = I to 1e-7 (the update is formed once for V* = 1 m/s and its last
//    column scaled by V*, here up to 84 m/s: 1e-8 at worst), or to
//    1e-11 / |dV/ds / V*| where that is larger: the update divides by
//    (dV/ds)/V*, which vanishes at the speed's extrema, where B is singular
//    (the walking-pace end at 35° has a node within 1e-6 of it, which errs
//    by 3.3e-6). Leaving out the
//    update's correction misses by 1e4, leaving out the columns' scaling
//    by 1e2.
// (B⁻¹B with the independent gradient is not a fair test: where dV/ds is
// small, near the speed maximum, B⁻¹ amplifies a 1e-7 error in the gradient
// to 1e-3.)
TEST(PrincipalArc, SpeedInverseInvertsTheSpeedNewtonMatrix) {
    const vehicle::Vehicle v = default_bike();
    constexpr int kSteer = equilibrium::kSize;
    int nodes = 0;
    for (const solver::PrincipalArc& arc : arcs_over_5_to_300_kmh(v)) {
        const double roll_deg = arc.roll_rad() * 180.0 / std::numbers::pi;
        const equilibrium::State scale = arc.unknowns(solver::ArcVector::Ones());
        solver::ArcVector D;
        D << scale, 1.0;
        for (std::size_t i = 0; i < arc.size(); ++i) {
            const solver::ArcNode& n = arc.node(i);
            const std::string where = std::to_string(roll_deg) + " deg, node " + std::to_string(i);
            const auto c = vehicle::configure(v, arc.roll_rad(), n.steer_rad, n.pitch_rad);
            const double h_steer = solver::ArcOptions{}.steer_difference_rad;
            const auto c_up = vehicle::configure(v, arc.roll_rad(), n.steer_rad + h_steer, n.pitch_rad);
            ASSERT_TRUE(c && c_up);
            auto speed = [&](const vehicle::Configuration& at, const equilibrium::State& x) {
                const std::optional<double> s = equilibrium::rear_speed(at, x);
                return s ? *s : kNaN;
            };
            const double speed_mps = speed(*c, n.x);
            solver::ArcVector gradient = solver::ArcVector::Zero();
            gradient[equilibrium::kOmegaSquared] = speed_mps / (2.0 * n.x[equilibrium::kOmegaSquared]);
            for (const int k : {equilibrium::kSlipRear, equilibrium::kSlipFront}) {
                auto central = [&](double h) {
                    equilibrium::State up = n.x, down = n.x;
                    up[k] += h;
                    down[k] -= h;
                    return (speed(*c, up) - speed(*c, down)) / (2.0 * h);
                };
                constexpr double h = 1e-6;
                gradient[k] = (4.0 * central(0.5 * h) - central(h)) / 3.0;
            }
            gradient[kSteer] = (speed(*c_up, n.x) - speed_mps) / h_steer;
            EXPECT_LT((gradient - n.speed_gradient).norm(), 1e-6 * gradient.norm()) << where;

            solver::ArcMatrix B;
            B.topLeftCorner<equilibrium::kSize, equilibrium::kSize>() = jacobian_at(v, arc, n);
            B.topRightCorner<equilibrium::kSize, 1>() =
                (equilibrium::residual(v, *c_up, n.x) - equilibrium::residual(v, *c, n.x)) / h_steer;
            B.bottomRows<1>() = n.speed_gradient.transpose() / speed_mps;
            // In the arc's scaled coordinates, where every unknown counts alike.
            const solver::ArcMatrix error = D.cwiseInverse().asDiagonal() *
                                            (arc.speed_inverse(i, speed_mps) * B - solver::ArcMatrix::Identity()) *
                                            D.asDiagonal();
            // (dV/ds)/V*: B·D t̂ = e₁₂ (dV/ds)/V*, so B is singular at the
            // speed's extrema and the update divides by this.
            const double slope = n.speed_gradient.dot(D.cwiseProduct(n.tangent)) / speed_mps;
            EXPECT_LT(error.cwiseAbs().maxCoeff(), std::max(1e-7, 1e-11 / std::abs(slope))) << where;
            ++nodes;
        }
    }
    EXPECT_GT(nodes, 30);
}

// The walking-pace end (the speed's minimum along the family, MODEL.md §6)
// is located to ArcOptions::end_resolution, not to the step the
// trace had there: against exact solves continued in δ from the arc's
// slowest node in steps of 0.001° (warm starts, no arc; up to 0.05° or a
// saturated tyre), the smallest speed lies within 0.002° of steer of that
// node, at 50°, 54° and 57° of roll on
// the default bike, where the walking-pace end is what ends the arc. With
// the end left where the step found it (resolution 1) the node lies 0.003°
// and 0.010° before the minimum at two of the three rolls.
TEST(PrincipalArc, WalkingPaceEndIsTheSpeedMinimum) {
    const vehicle::Vehicle v = default_bike();
    for (const double roll_deg : {50.0, 54.0, 57.0}) {
        solver::PrincipalArc arc(v, deg(roll_deg));
        arc.cover_steer(deg(80.0));
        ASSERT_EQ(arc.low_speed_end().reason, NoTurnReason::beyond_arc_start) << roll_deg;
        const solver::ArcNode& end = arc.node(0);
        equilibrium::State x = end.x;
        double slowest_steer = end.steer_rad, slowest = end.speed_mps;
        for (int k = 1; k <= 50; ++k) {
            const double steer = end.steer_rad + deg(0.001 * k);
            const PointResult p = solver::solve_point(v, deg(roll_deg), steer, {}, &x);
            // Past the minimum a tyre may saturate (at 54°, 0.015° on).
            if (p.status != PointStatus::solved) break;
            x = p.solution;
            if (p.speed_mps < slowest) {
                slowest = p.speed_mps;
                slowest_steer = steer;
            }
        }
        EXPECT_LT(std::abs(slowest_steer - end.steer_rad), deg(0.002)) << roll_deg;
    }
}

// A turning point in δ is located to ArcOptions::end_resolution, and its
// reason is read there: at −49° on the default bike the arc folds at
// 4.5372° of steer (373 km/h) with both tyres near their peaks, and the
// ratio of ∂F/∂λ to its value at zero slip is the front's 0.860 against the
// rear's 0.881 at the fold, while 1e-3 of arclength past it the two have
// crossed. Checked against exact solves continued in δ towards the fold in
// steps of 1e-4° (warm starts, no arc): the last steer that solves lies
// within 2e-4° of the arc's last node, and there the front's ratio is the
// smaller. With the fold left where the step found it (resolution 1) the
// reason read is the rear's.
TEST(PrincipalArc, FoldReasonIsReadAtTheFold) {
    const vehicle::Vehicle v = default_bike();
    const double roll = deg(-49.0);
    solver::PrincipalArc arc(v, roll);
    arc.cover_steer(deg(8.0));
    ASSERT_TRUE(arc.high_speed_end().reached && arc.high_speed_end().fold);
    EXPECT_EQ(arc.high_speed_end().reason, NoTurnReason::tyre_saturated_front);
    const solver::ArcNode& last = arc.node(arc.size() - 1);
    // Continue in δ (countersteer: rising) from 0.005° before the fold.
    double steer = last.steer_rad - deg(0.005);
    PointResult p = solver::solve_point(v, roll, steer, {}, &last.x);
    ASSERT_EQ(p.status, PointStatus::solved);
    PointResult reached = p;
    for (int k = 0; k < 200; ++k) {
        steer += deg(1e-4);
        p = solver::solve_point(v, roll, steer, {}, &reached.solution);
        if (p.status != PointStatus::solved) break;
        reached = p;
    }
    EXPECT_LT(std::abs(reached.steer_rad - last.steer_rad), deg(2e-4));
    const std::optional<vehicle::Configuration> c = vehicle::configure(v, roll, reached.steer_rad, reached.pitch_rad);
    ASSERT_TRUE(c);
    auto ratio = [&](int i, double camber) {
        const tyre::Tyre& t = i == 0 ? v.rear_wheel.tyre : v.front_wheel.tyre;
        const equilibrium::WheelUnknowns& u = equilibrium::kWheelUnknowns[i];
        const equilibrium::State& x = reached.solution;
        return equilibrium::tyre_law_slopes(t, x[u.slip], camber, x[u.load], x[u.kappa]).dFy_dslip /
               equilibrium::tyre_law_slopes(t, 0.0, camber, x[u.load], x[u.kappa]).dFy_dslip;
    };
    EXPECT_LT(ratio(1, c->front.camber_rad), ratio(0, c->rear.camber_rad));
}

// Towards higher speed the step grows where the predictor is accurate
// (ArcOptions::growth_predictor_error): at 5° of roll the arc above 100 km/h
// takes long steps, and its Hermite interpolant stays within the design's
// 1e-6–7e-5 of the arc at mid-segment (ArcOptions), checked against exact
// solves at each mid-segment δ, far inside predictor_trust.
TEST(PrincipalArc, StepsGrowWhereThePredictorIsAccurate) {
    const vehicle::Vehicle v = default_bike();
    solver::PrincipalArc arc(v, deg(5.0));
    arc.cover_speed(250.0 / 3.6);
    int fast_nodes = 0;
    double worst = 0.0;
    for (std::size_t i = 0; i + 1 < arc.size(); ++i) {
        if (arc.node(i).speed_mps < 100.0 / 3.6) continue;
        ++fast_nodes;
        const solver::ArcVector y = arc.between(i, 0.5);
        const equilibrium::State start = arc.unknowns(y);
        const PointResult p = solver::solve_point(v, arc.roll_rad(), y[equilibrium::kSize], {}, &start);
        ASSERT_EQ(p.status, PointStatus::solved) << i;
        worst = std::max(worst, arc.distance(p.solution, start));
    }
    EXPECT_GT(arc.node(arc.size() - 1).speed_mps, 250.0 / 3.6);
    // 34 nodes above 100 km/h with the iteration-count rule alone.
    EXPECT_LE(fast_nodes, 16);
    EXPECT_LT(worst, 7e-5);
}

}  // namespace
}  // namespace steadyturn
