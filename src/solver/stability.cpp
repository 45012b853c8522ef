#include "solver/stability.hpp"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>

#include "solver/point_solver.hpp"

namespace steadyturn::solver {
namespace {

void analyse(const vehicle::Vehicle& v, StabilityPoint& out) {
    const dynamics::RelativeEquilibrium eq = dynamics::relative_equilibrium(v, out.point, out.control);
    out.check_relative_equilibrium = dynamics::equilibrium_check(eq.model, eq.state);
    out.spectrum = dynamics::spectrum(eq.model, eq.state);
}

}  // namespace

StabilityPoint stability_at_point(const vehicle::Vehicle& v, double roll_rad, double steer_rad,
                                  dynamics::Control control) {
    StabilityPoint out;
    out.control = control;
    out.point = solve_point(v, roll_rad, steer_rad);
    out.status = std::string(to_string(out.point.status));
    out.reason = out.point.reason == NoTurnReason::none ? "" : std::string(to_string(out.point.reason));
    if (out.point.status == PointStatus::solved) analyse(v, out);
    return out;
}

StabilityPoint stability_straight(const vehicle::Vehicle& v, double speed_mps, dynamics::Control control) {
    StabilityPoint out;
    out.control = control;
    out.status = "straight_running";
    const dynamics::RelativeEquilibrium eq = dynamics::straight_running(v, speed_mps, control);
    out.point.roll_rad = 0.0;
    out.point.steer_rad = 0.0;
    out.point.speed_mps = speed_mps;
    out.point.yaw_rate_radps = 0.0;
    out.point.steer_torque_Nm = eq.model.steer_torque_Nm;
    out.point.drive_torque_Nm = eq.model.drive_torque_Nm;
    out.check_relative_equilibrium = dynamics::equilibrium_check(eq.model, eq.state);
    out.spectrum = dynamics::spectrum(eq.model, eq.state);
    return out;
}

StabilityPoint stability_at_trim(const vehicle::Vehicle& v, const TrimTarget& target, dynamics::Control control) {
    if (target.roll_rad && *target.roll_rad == 0.0 && target.speed_mps && !target.radius_m) {
        return stability_straight(v, *target.speed_mps, control);
    }
    StabilityPoint out;
    out.control = control;
    const TrimResult t = trim(v, target);
    out.point = t.point;
    if (t.status != TrimStatus::trimmed) {
        out.status = std::string(to_string(t.status));
        out.reason = t.reason;
        return out;
    }
    out.status = "solved";
    analyse(v, out);
    return out;
}

namespace {

// A locus' step whose mode matching is not clear (dynamics::clear_match) is
// halved, recursively, down to this many halvings (a step of 1 m/s to
// 1/64 m/s, each intermediate a trim): the names then pass through the
// intermediate speeds, which are not reported.
constexpr int kMaxSubdivisions = 6;

StabilityPoint locus_point(const vehicle::Vehicle& v, double roll_rad, double speed, dynamics::Control control) {
    if (roll_rad == 0.0) return stability_straight(v, speed, control);
    TrimTarget target;
    target.speed_mps = speed;
    target.roll_rad = roll_rad;
    return stability_at_trim(v, target, control);
}

// Names from `previous` (at speed_a) to `current` (at speed_b), through
// intermediate speeds where a direct match is not clear.
void follow(const vehicle::Vehicle& v, double roll_rad, dynamics::Control control, const dynamics::Spectrum& previous,
            double speed_a, dynamics::Spectrum& current, double speed_b, int depth) {
    if (depth < kMaxSubdivisions && !dynamics::clear_match(previous, current)) {
        const double mid = 0.5 * (speed_a + speed_b);
        StabilityPoint between = locus_point(v, roll_rad, mid, control);
        if (between.has_spectrum()) {
            follow(v, roll_rad, control, previous, speed_a, between.spectrum, mid, depth + 1);
            follow(v, roll_rad, control, between.spectrum, mid, current, speed_b, depth + 1);
            return;
        }
    }
    dynamics::carry_names(previous, current);
}

}  // namespace

std::vector<StabilityPoint> root_locus(const vehicle::Vehicle& v, double roll_rad,
                                       const std::vector<double>& speeds_mps, dynamics::Control control) {
    std::vector<StabilityPoint> locus;
    locus.reserve(speeds_mps.size());  // `previous` points into it
    const StabilityPoint* previous = nullptr;
    double previous_speed = 0.0;
    for (double speed : speeds_mps) {
        locus.push_back(locus_point(v, roll_rad, speed, control));
        StabilityPoint& here = locus.back();
        if (!here.has_spectrum()) continue;
        if (previous != nullptr) follow(v, roll_rad, control, previous->spectrum, previous_speed, here.spectrum, speed, 0);
        previous = &here;
        previous_speed = speed;
    }
    return locus;
}

std::vector<dynamics::Spectrum> map_spectra(const vehicle::Vehicle& v, const std::vector<PointResult>& points,
                                            dynamics::Control control, unsigned threads) {
    std::vector<dynamics::Spectrum> out(points.size());
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    std::atomic<std::size_t> next{0};
    // Points are independent: each worker takes the next unclaimed one.
    auto work = [&] {
        for (std::size_t i = next++; i < points.size(); i = next++) {
            if (points[i].status != PointStatus::solved) continue;
            const dynamics::RelativeEquilibrium eq = dynamics::relative_equilibrium(v, points[i], control);
            // The turn's own loads start the load solve (the map's solve
            // has them): no fresh Jacobian on the way.
            const PointResult& p = points[i];
            const dynamics::LoadGuess guess{{p.rear.load_N, p.front.load_N},
                                            {p.rear.longitudinal_force_N, p.front.longitudinal_force_N},
                                            {p.rear.lateral_force_N, p.front.lateral_force_N}};
            out[i] = dynamics::spectrum(eq.model, eq.state, &guess);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    return out;
}

}  // namespace steadyturn::solver
