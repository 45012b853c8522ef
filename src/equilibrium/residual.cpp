#include "equilibrium/residual.hpp"

#include <limits>
#include <memory>
#include <new>

#include <unsupported/Eigen/AutoDiff>

#include "equilibrium/dynamics.hpp"

namespace steadyturn::equilibrium {
namespace {

using Derivatives = Eigen::Matrix<double, kSize, 1>;
using Dual = Eigen::AutoDiffScalar<Derivatives>;

bool is_rigid(const tyre::Tyre& t, TyreLaws laws) {
    return laws == TyreLaws::rigid || t.kind == tyre::TyreModelKind::rigid;
}

template <class T>
StateVector<T> residual_from(const vehicle::Vehicle& v, const vehicle::Configuration& c, const Dynamics<T>& d,
                             TyreLaws laws) {
    StateVector<T> r;
    if (!d.has_turn_centre) {
        r.setConstant(T(std::numeric_limits<double>::quiet_NaN()));
        return r;
    }
    const ResidualScales s = residual_scales(v);
    // MODEL.md §6 (1): Σ external forces = Σ m a_G.
    const Vec3<T> f = force_imbalance(d, kAllBodies) / s.force_N;
    // MODEL.md §6 (2): moments about the rear contact point.
    const Vec3<T> m = moment_imbalance(d, kAllBodies, c.rear.contact_m) / s.moment_Nm;
    for (int k = 0; k < 3; ++k) {
        r[kForceX + k] = f[k];
        r[kMomentX + k] = m[k];
    }
    // MODEL.md §6 (3): front wheel spin balance about w_f (frictionless bearing).
    r[kFrontSpin] = moment_imbalance(d, std::array<int, 1>{kFrontWheel}, c.front.centre_m)
                        .dot(c.front.spin_axis.cast<T>()) /
                    s.front_spin_Nm;
    // MODEL.md §6 (4): tyre laws, or λ = 0 and κ = 0 for a rigid tyre.
    const std::array<const tyre::Tyre*, 2> tyres{&v.rear_wheel.tyre, &v.front_wheel.tyre};
    const std::array<int, 2> lateral_law{kLawLateralRear, kLawLateralFront};
    const std::array<int, 2> longitudinal_law{kLawLongitudinalRear, kLawLongitudinalFront};
    for (int i = 0; i < 2; ++i) {
        const WheelDynamics<T>& w = d.wheels[i];
        if (is_rigid(*tyres[i], laws)) {
            r[lateral_law[i]] = w.slip_rad;
            r[longitudinal_law[i]] = w.kappa;
        } else {
            r[lateral_law[i]] = (w.lateral_N - w.law.Fy_N) / s.force_N;
            r[longitudinal_law[i]] = (w.longitudinal_N - w.law.Fx_N) / s.force_N;
        }
    }
    return r;
}

template <class T>
StateVector<T> residual_of(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                           const StateVector<T>& x, TyreLaws laws) {
    const Dynamics<T> d = evaluate_dynamics(v, c, x, laws == TyreLaws::rigid);
    return residual_from<T>(v, c, d, laws);
}

}  // namespace

ResidualScales residual_scales(const vehicle::Vehicle& v) {
    const double weight_N = v.total_mass_kg() * v.gravity_mps2;
    return {weight_N, weight_N * v.wheelbase_m, weight_N * v.front_wheel.tyre.geometry.outer_radius_m};
}

State residual(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
               TyreLaws laws) {
    return residual_of<double>(v, c, x, laws);
}

State residual(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
               TyreLaws laws, Dynamics<double>& dynamics) {
    // Built in place (guaranteed copy elision), not assigned from a temporary.
    std::destroy_at(&dynamics);
    ::new (static_cast<void*>(&dynamics)) Dynamics<double>(evaluate_dynamics(v, c, x, laws == TyreLaws::rigid));
    return residual_from<double>(v, c, dynamics, laws);
}

void linearise(const vehicle::Vehicle& v, const vehicle::Configuration& c, const State& x,
               TyreLaws laws, State& r, Jacobian& J) {
    StateVector<Dual> xd;
    for (int k = 0; k < kSize; ++k) xd[k] = Dual(x[k], kSize, k);
    const StateVector<Dual> rd = residual_of<Dual>(v, c, xd, laws);
    for (int i = 0; i < kSize; ++i) {
        r[i] = rd[i].value();
        J.row(i) = rd[i].derivatives().transpose();
    }
}

}  // namespace steadyturn::equilibrium
