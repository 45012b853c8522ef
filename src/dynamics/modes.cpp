#include "dynamics/modes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include <Eigen/Eigenvalues>

namespace steadyturn::dynamics {
namespace {

using Complex = std::complex<double>;

// A family of relative equilibria at the held inputs exists (MODEL.md §12)
// when nothing dissipates: no aero, no rolling resistance, and either both
// tyres rigid or straight running (slipping tyres do no work at zero slip).
bool has_neutral_family(const Model& m, const StateVector& x) {
    const vehicle::Vehicle& v = *m.vehicle;
    const bool lossless = (v.aero.air_density_kgpm3 == 0.0 ||
                           (v.aero.drag_area_m2 == 0.0 && v.aero.lift_area_m2 == 0.0)) &&
                          v.rear_wheel.rolling_resistance == 0.0 && v.front_wheel.rolling_resistance == 0.0;
    if (!lossless) return false;
    if (is_rigid(v.rear_wheel.tyre) && is_rigid(v.front_wheel.tyre)) return true;
    const StateLayout& L = m.layout;
    const double steer = L.has(kSteer) ? x[L.at(kSteer)] : m.locked_steer_rad;
    return x[L.at(kRoll)] == 0.0 && steer == 0.0;
}

// Scales that make the state components comparable (the check's units of
// MODEL.md §12): angles as they are, rates × √(p/g), speeds / √(g p),
// spins × r / √(g p), lagged slips as they are.
StateVector state_scales(const Model& m) {
    const vehicle::Vehicle& v = *m.vehicle;
    const double time = std::sqrt(v.wheelbase_m / v.gravity_mps2);
    const double speed = std::sqrt(v.gravity_mps2 * v.wheelbase_m);
    const std::array<double, kComponentCount> scale{
        1.0, 1.0, time, time, 1.0 / speed, 1.0 / speed, time,
        v.rear_wheel.tyre.geometry.outer_radius_m / speed, v.front_wheel.tyre.geometry.outer_radius_m / speed,
        1.0, 1.0};
    StateVector out(m.layout.size);
    for (int c = 0; c < kComponentCount; ++c) {
        if (m.layout.has(static_cast<Component>(c))) out[m.layout.at(static_cast<Component>(c))] = scale[c];
    }
    return out;
}

bool oscillatory(const Mode& mode) { return mode.eigenvalue.imag() != 0.0; }

using ComplexSystemMatrix =
    Eigen::Matrix<std::complex<double>, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxStateSize, kMaxStateSize>;

template <class Matrix>
bool eigen_decomposition_as(const SystemMatrix& A, ComplexStateVector& values, ComplexSystemMatrix& vectors) {
    const Eigen::EigenSolver<Matrix> es(Matrix(A), true);
    if (es.info() != Eigen::Success) return false;
    values = es.eigenvalues();
    // Once: eigenvectors() builds the whole complex matrix on every call.
    vectors = es.eigenvectors();
    return true;
}

// Eigenvalues and eigenvectors of A; false when the QR iteration fails.
// Fixed-capacity matrices throughout (no heap allocation per point); the
// full layout (slipping tyres with lag, free control: every map point of
// the default bike) on a matrix of fixed size, which Eigen's Hessenberg and
// Schur steps run faster on.
bool eigen_decomposition(const SystemMatrix& A, ComplexStateVector& values, ComplexSystemMatrix& vectors) {
    if (A.rows() == kMaxStateSize) {
        return eigen_decomposition_as<Eigen::Matrix<double, kMaxStateSize, kMaxStateSize>>(A, values, vectors);
    }
    return eigen_decomposition_as<SystemMatrix>(A, values, vectors);
}

// Upright on a left/right symmetric vehicle the in-plane modes (forward
// speed, spins) decouple exactly from the lateral ones (roll, steer, yaw,
// sideslip, lagged slips): the lateral components of their unit shapes are
// round-off, 1e-17–1e-20 on the GSX-R1000 at 5 m/s, and q = |δ̂/φ̂| is then a
// ratio of round-off that picked `castor` at random between two in-plane
// roots. Below this squared lateral share (components below 1e-10, a
// million times a unit vector's round-off) a mode is in plane.
constexpr double kRoundOffShare = 1e-20;

// One entry per real mode or per pair (the member with Im s > 0).
std::vector<int> representatives(const Spectrum& s) {
    std::vector<int> out;
    for (int i = 0; i < static_cast<int>(s.modes.size()); ++i) {
        if (s.modes[i].eigenvalue.imag() >= 0.0) out.push_back(i);
    }
    return out;
}

void name_pair(Spectrum& s, int i, const std::string& name) {
    s.modes[i].name = name;
    const Complex conj = std::conj(s.modes[i].eigenvalue);
    for (Mode& other : s.modes) {
        if (other.eigenvalue == conj && other.eigenvalue.imag() < 0.0) other.name = name;
    }
}

double similarity(const Mode& a, const Mode& b) {
    if (a.shape.size() != b.shape.size()) return 0.0;
    // Conjugate members have conjugate shapes; compare Im ≥ 0 members.
    return std::abs(a.shape.dot(b.shape));
}

}  // namespace

Spectrum spectrum(const Model& m, const StateVector& x, const LoadGuess* guess) {
    Spectrum out;
    StateVector rate;
    SystemMatrix A;
    SpeedJacobian speeds;
    if (!linearise(m, x, rate, A, &speeds, guess)) return out;
    const int n = m.layout.size;
    out.trace = A.trace();
    ComplexStateVector values;
    ComplexSystemMatrix vectors;
    if (!eigen_decomposition(A, values, vectors)) return out;
    const StateVector scale = state_scales(m);
    const StateLayout& L = m.layout;
    const double p = m.vehicle->wheelbase_m;
    out.modes.reserve(n);
    for (int i = 0; i < n; ++i) {
        Mode mode;
        mode.eigenvalue = values[i];
        const ComplexStateVector vec = vectors.col(i);
        mode.shape = scale.cast<Complex>().cwiseProduct(vec);
        mode.shape /= mode.shape.norm();
        const Complex s = mode.eigenvalue;
        mode.frequency_Hz = std::abs(s.imag()) / (2.0 * std::numbers::pi);
        mode.damping_ratio = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 0.0;
        mode.time_to_half_or_double_s =
            s.real() != 0.0 ? std::log(2.0) / std::abs(s.real()) : std::numeric_limits<double>::infinity();
        // Shape: φ̂, δ̂ from the state; r̂, v̂ through the speeds' Jacobian
        // (for rigid tyres they are dependent speeds).
        const Complex roll = vec[L.at(kRoll)];
        const Complex steer = L.has(kSteer) ? vec[L.at(kSteer)] : Complex(0.0);
        const Complex yaw_rate = (speeds.row(kYawRate).cast<Complex>() * vec)(0);
        const Complex lateral_speed = (speeds.row(kSideways).cast<Complex>() * vec)(0);
        mode.steer_roll_ratio = std::abs(roll) > 0.0 ? std::abs(steer) / std::abs(roll)
                                                     : std::numeric_limits<double>::infinity();
        const double s_abs = std::abs(s);
        mode.roll = std::abs(roll);
        mode.steer = std::abs(steer);
        mode.yaw = s_abs > 0.0 ? std::abs(yaw_rate) / s_abs : 0.0;
        mode.lateral = s_abs > 0.0 ? std::abs(lateral_speed) / (s_abs * p) : 0.0;
        const double largest = std::max({mode.roll, mode.steer, mode.yaw, mode.lateral});
        if (largest > 0.0) {
            mode.roll /= largest;
            mode.steer /= largest;
            mode.yaw /= largest;
            mode.lateral /= largest;
        }
        out.modes.push_back(mode);
    }
    std::sort(out.modes.begin(), out.modes.end(), [](const Mode& a, const Mode& b) {
        if (a.eigenvalue.real() != b.eigenvalue.real()) return a.eigenvalue.real() > b.eigenvalue.real();
        return a.eigenvalue.imag() > b.eigenvalue.imag();
    });

    std::vector<bool> named(out.modes.size(), false);
    int neutral = -1;
    if (has_neutral_family(m, x)) {
        // The family's tangent: the null vector of A (smallest singular value).
        const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Eigen::MatrixXd(A), Eigen::ComputeFullV);
        ComplexStateVector tangent = scale.cwiseProduct(svd.matrixV().col(n - 1)).cast<Complex>();
        tangent /= tangent.norm();
        double best = -1.0;
        for (int i = 0; i < static_cast<int>(out.modes.size()); ++i) {
            if (oscillatory(out.modes[i])) continue;
            const double c = std::abs(tangent.dot(out.modes[i].shape));
            if (c > best) {
                best = c;
                neutral = i;
            }
        }
        if (neutral >= 0) {
            out.modes[neutral].name = "neutral";
            named[neutral] = true;
        }
    }
    // Squared parts of each mode's shape along the motion (forward speed,
    // spins) and across it (everything else), once per mode.
    std::vector<std::pair<double, double>> parts(out.modes.size());
    for (std::size_t i = 0; i < out.modes.size(); ++i) {
        auto& [along, across] = parts[i];
        for (int c = 0; c < kComponentCount; ++c) {
            const Component comp = static_cast<Component>(c);
            if (!L.has(comp)) continue;
            const double a = std::abs(out.modes[i].shape[L.at(comp)]);
            if (comp == kForwardState || comp == kRearSpinState || comp == kFrontSpinState) {
                along += a * a;
            } else {
                across += a * a;
            }
        }
    }
    // Speed mode: forward speed and spins dominate (slipping or lossy models).
    auto longitudinal_share = [&](int i) { return parts[i].first / (parts[i].first + parts[i].second); };
    // In plane: the part across the motion is round-off, so q is a ratio of
    // round-off and the mode is none of the lateral modes.
    auto in_plane = [&](int i) { return parts[i].second < kRoundOffShare * (parts[i].first + parts[i].second); };
    // Share of the lagged slips in a shape: tyre-lag modes are not the weave.
    auto lag_share = [&](const Mode& mode) {
        double lag = 0.0;
        for (Component c : {kRearLag, kFrontLag}) {
            if (L.has(c)) lag += std::norm(mode.shape[L.at(c)]);
        }
        return lag;  // the shape has unit norm
    };
    const std::vector<int> reps = representatives(out);
    // Weave: of the oscillatory pairs that are not mostly tyre lag and are
    // led by roll (roll the largest participation), the lowest in
    // frequency; if none is led by roll, of all. Not §12's "smallest q":
    // on slipping tyres at low speed a roll-sideslip oscillation near 8 Hz
    // has a q as small as the weave's (docs/stability.md).
    auto roll_led = [](const Mode& mode) { return mode.roll >= std::max({mode.steer, mode.yaw, mode.lateral}); };
    int weave = -1;
    for (bool need_roll_lead : {true, false}) {
        for (int i : reps) {
            const Mode& mode = out.modes[i];
            if (named[i] || !oscillatory(mode) || lag_share(mode) >= 0.5 || in_plane(i)) continue;
            if (need_roll_lead && !roll_led(mode)) continue;
            if (weave < 0 || mode.frequency_Hz < out.modes[weave].frequency_Hz) weave = i;
        }
        if (weave >= 0) break;
    }
    if (weave >= 0) {
        name_pair(out, weave, "weave");
        named[weave] = true;
    }
    int wobble = -1;
    int castor = -1;
    int speed = -1;
    double speed_share = 0.5;  // more than half of the shape along the motion
    for (int i : reps) {
        if (named[i]) continue;
        const Mode& mode = out.modes[i];
        if (oscillatory(mode)) {
            if (!in_plane(i) && mode.steer_roll_ratio > kSteerDominated &&
                (wobble < 0 || mode.steer_roll_ratio > out.modes[wobble].steer_roll_ratio)) {
                wobble = i;
            }
            continue;
        }
        const double share = longitudinal_share(i);
        if (share > speed_share) {
            speed_share = share;
            speed = i;
        }
    }
    if (wobble >= 0) {
        name_pair(out, wobble, "wobble");
        named[wobble] = true;
    }
    if (speed >= 0) {
        out.modes[speed].name = "speed";
        named[speed] = true;
    }
    for (int i : reps) {
        if (named[i] || oscillatory(out.modes[i]) || in_plane(i)) continue;
        if (out.modes[i].steer_roll_ratio > kSteerDominated &&
            (castor < 0 || out.modes[i].steer_roll_ratio > out.modes[castor].steer_roll_ratio)) {
            castor = i;
        }
    }
    if (castor >= 0) {
        out.modes[castor].name = "castor";
        named[castor] = true;
    }
    int capsize = -1;
    for (int i : reps) {
        if (named[i] || oscillatory(out.modes[i]) || in_plane(i)) continue;
        if (capsize < 0 || std::abs(out.modes[i].eigenvalue) < std::abs(out.modes[capsize].eigenvalue)) capsize = i;
    }
    if (capsize >= 0) {
        out.modes[capsize].name = "capsize";
        named[capsize] = true;
        if (neutral >= 0) {
            // MODEL.md §12: near its zero crossing capsize and the exact zero
            // form a Jordan block; trace A minus the other roots resolves it.
            Complex others = 0.0;
            for (int i = 0; i < static_cast<int>(out.modes.size()); ++i) {
                if (i != capsize && i != neutral) others += out.modes[i].eigenvalue;
            }
            const double s = out.trace - others.real();
            Mode& c = out.modes[capsize];
            c.eigenvalue = Complex(s, 0.0);
            c.damping_ratio = s > 0.0 ? -1.0 : 1.0;
            c.time_to_half_or_double_s =
                s != 0.0 ? std::log(2.0) / std::abs(s) : std::numeric_limits<double>::infinity();
        }
    }
    for (std::size_t i = 0; i < out.modes.size(); ++i) {
        if (out.modes[i].name.empty()) out.modes[i].name = oscillatory(out.modes[i]) ? "oscillatory" : "real";
    }
    out.largest_real = -std::numeric_limits<double>::infinity();
    for (const Mode& mode : out.modes) {
        if (mode.name == "neutral") continue;
        out.largest_real = std::max(out.largest_real, mode.eigenvalue.real());
    }
    out.stable = out.largest_real < 0.0;
    return out;
}

namespace {

// The greedy one-to-one assignment of carry_names, on decreasing similarity
// of the Im s ≥ 0 members, each with its score.
struct Assignment {
    int old_index, new_index;
    double score;
};

std::vector<Assignment> assign(const Spectrum& previous, const Spectrum& current) {
    const std::vector<int> old_reps = representatives(previous);
    const std::vector<int> new_reps = representatives(current);
    struct Pair {
        double score;
        int old_index, new_index;
    };
    std::vector<Pair> pairs;
    for (int o : old_reps) {
        for (int c : new_reps) pairs.push_back({similarity(previous.modes[o], current.modes[c]), o, c});
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair& a, const Pair& b) { return a.score > b.score; });
    std::vector<bool> old_used(previous.modes.size(), false);
    std::vector<bool> new_done(current.modes.size(), false);
    std::vector<Assignment> out;
    for (const Pair& pr : pairs) {
        if (old_used[pr.old_index] || new_done[pr.new_index]) continue;
        old_used[pr.old_index] = true;
        new_done[pr.new_index] = true;
        out.push_back({pr.old_index, pr.new_index, pr.score});
    }
    return out;
}

}  // namespace

bool generic(const std::string& name) { return name == "real" || name == "oscillatory"; }

// The mode among `candidates` of `other` whose shape `mode` matches best, or −1.
int best_match(const Mode& mode, const Spectrum& other, const std::vector<int>& candidates) {
    int best = -1;
    double score = -1.0;
    for (int c : candidates) {
        const double sc = similarity(mode, other.modes[c]);
        if (sc > score) {
            score = sc;
            best = c;
        }
    }
    return best;
}

namespace {

// `name`, or, when a mode of `s` holds it already, `name` with the first
// free suffix _2, _3, ...: one mode per name (a pair counting once).
std::string unused_name(const Spectrum& s, const std::string& name) {
    if (generic(name)) return name;
    auto held = [&](const std::string& n) {
        return std::any_of(s.modes.begin(), s.modes.end(), [&](const Mode& m) { return m.name == n; });
    };
    std::string candidate = name;
    for (int k = 2; held(candidate); ++k) candidate = name + "_" + std::to_string(k);
    return candidate;
}

}  // namespace

void carry_names(const Spectrum& previous, Spectrum& current) {
    const std::vector<int> old_reps = representatives(previous);
    const std::vector<int> new_reps = representatives(current);
    // The names the rules gave this point on its own (spectrum()).
    std::vector<std::string> by_rules;
    for (const Mode& mode : current.modes) by_rules.push_back(mode.name);
    std::vector<bool> new_done(current.modes.size(), false);
    std::vector<bool> old_used(previous.modes.size(), false);
    for (const Assignment& a : assign(previous, current)) {
        new_done[a.new_index] = true;
        old_used[a.old_index] = true;
        name_pair(current, a.new_index, previous.modes[a.old_index].name);
    }
    // Fewer modes than before (two real roots merged into a pair): a named
    // mode left over passes its name to the mode it matches best if that
    // one only carries a generic name (capsize merging with a tyre-lag root
    // stays capsize).
    for (int o : old_reps) {
        if (old_used[o] || generic(previous.modes[o].name)) continue;
        const int best = best_match(previous.modes[o], current, new_reps);
        if (best >= 0 && generic(current.modes[best].name)) name_pair(current, best, previous.modes[o].name);
    }
    // More modes than before (a pair split into two real roots): each extra
    // takes the name of the previous mode it matches best, with a suffix
    // when a mode holds that name already (the root matched one to one
    // keeps it: weave and weave_2).
    for (int c : new_reps) {
        if (new_done[c]) continue;
        const int best = best_match(current.modes[c], previous, old_reps);
        if (best >= 0) name_pair(current, c, unused_name(current, previous.modes[best].name));
    }
    // A generic name follows the kind of the mode it lands on.
    for (Mode& mode : current.modes) {
        if (generic(mode.name)) mode.name = oscillatory(mode) ? "oscillatory" : "real";
    }
    // A mode that continuity leaves generic takes the name the rules give it
    // here when no mode holds that name: a mode the rules did not recognise
    // at the sweep's first point (the wobble at 45° and 5 m/s, not yet
    // steer-dominated) is named where they first do, as a point of its own
    // is.
    for (int c : new_reps) {
        const std::string& rule = by_rules[c];
        if (!generic(current.modes[c].name) || generic(rule) || find_mode(current, rule) != nullptr) continue;
        name_pair(current, c, rule);
    }
}

bool clear_match(const Spectrum& previous, const Spectrum& current) {
    for (const Assignment& a : assign(previous, current)) {
        if (generic(previous.modes[a.old_index].name)) continue;  // unnamed modes need no following
        if (a.score < kClearMatch) return false;
    }
    return true;
}

const Mode* find_mode(const Spectrum& s, std::string_view name) {
    for (const Mode& m : s.modes) {
        if (m.name == name && m.eigenvalue.imag() >= 0.0) return &m;
    }
    return nullptr;
}

ModeSummary summarise(const Spectrum& s) {
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    ModeSummary out{kNaN, kNaN, kNaN, kNaN, kNaN, kNaN, false};
    if (s.modes.empty()) return out;
    if (const Mode* w = find_mode(s, "weave")) {
        out.weave_frequency_Hz = w->frequency_Hz;
        out.weave_damping_ratio = w->damping_ratio;
    }
    if (const Mode* w = find_mode(s, "wobble")) {
        out.wobble_frequency_Hz = w->frequency_Hz;
        out.wobble_damping_ratio = w->damping_ratio;
    }
    if (const Mode* c = find_mode(s, "capsize")) out.capsize_rate_per_s = c->eigenvalue.real();
    out.largest_real_per_s = s.largest_real;
    out.stable = s.stable;
    return out;
}

}  // namespace steadyturn::dynamics
