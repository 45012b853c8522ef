#include "dynamics/unknowns_jacobian.hpp"

#include <unsupported/Eigen/AutoDiff>

namespace steadyturn::dynamics {
namespace {

// A slipping tyre's law at its lagged slip, camber, load and κ, with
// ∂(F_x, F_y, M_z)/∂N (zeros for a rigid tyre, whose M_z is zero).
void law_and_load_derivatives(const tyre::Tyre& t, const Kinematics<double>& k, int wheel, double load_N,
                              tyre::TyreForces<double>& value, tyre::TyreForces<double>& d_load) {
    if (is_rigid(t)) {
        value = d_load = {0.0, 0.0, 0.0};
        return;
    }
    using Dual1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
    const WheelGeometry<double>& w = eom_detail::wheel_of(k.pose, wheel);
    const tyre::TyreForces<Dual1> law = tyre::tyre_forces<Dual1>(t, Dual1(k.force_slip[wheel]), Dual1(w.camber),
                                                                 Dual1(load_N, 1, 0), Dual1(k.kappa[wheel]));
    value = {law.Fx_N.value(), law.Fy_N.value(), law.Mz_Nm.value()};
    d_load = {law.Fx_N.derivatives()[0], law.Fy_N.derivatives()[0], law.Mz_Nm.derivatives()[0]};
}

}  // namespace

LawsAtLoads laws_at_loads(const Model& m, const Kinematics<double>& k, const Unknowns<double>& z) {
    LawsAtLoads out;
    for (int i = 0; i < 2; ++i) {
        law_and_load_derivatives(eom_detail::tyre_of(m, i), k, i, z[eom_detail::kWheelSlots[i].load], out.value[i],
                                 out.d_load[i]);
    }
    return out;
}

UnknownsMatrix unknowns_jacobian(const Model& m, const Kinematics<double>& k, const Unknowns<double>& z,
                                 const LawsAtLoads* laws) {
    const LawsAtLoads own = laws != nullptr ? LawsAtLoads{} : laws_at_loads(m, k, z);
    const LawsAtLoads& at = laws != nullptr ? *laws : own;
    const vehicle::Vehicle& v = *m.vehicle;
    const Pose<double>& p = k.pose;
    const PartialVelocities<double>& pv = k.partials;
    UnknownsMatrix J = UnknownsMatrix::Zero();

    // Rate block of Kane's rows: minus the mass matrix (see the header).
    struct Body {
        int centre, omega;
        double mass_kg;
        Mat3<double> inertia;
    };
    const std::array<Body, 4> bodies{{
        {kRearFrameCentre, kOmegaRearFrame, m.rear_frame.mass_kg, p.rear_frame_inertia},
        {kFrontFrameCentre, kOmegaFrontFrame, v.front_frame.mass_kg, p.front_frame_inertia},
        {kRearCentre, kOmegaRearWheel, v.rear_wheel.mass_kg, eom_detail::wheel_inertia(v.rear_wheel, p.rear.axis)},
        {kFrontCentre, kOmegaFrontWheel, v.front_wheel.mass_kg,
         eom_detail::wheel_inertia(v.front_wheel, p.front.axis)},
    }};
    for (const Body& b : bodies) {
        Eigen::Matrix<double, 3, kSpeedCount> lin, ang, ang_inertia;
        for (int j = 0; j < kSpeedCount; ++j) {
            lin.col(j) = pv[j][b.centre];
            ang.col(j) = pv[j][b.omega];
        }
        ang_inertia = b.inertia.lazyProduct(ang);
        // Lazy (coefficient-wise) products: at 9×3×9 Eigen would otherwise
        // call its blocked matrix product, several times slower at this size.
        J.topLeftCorner<kSpeedCount, kSpeedCount>() -=
            b.mass_kg * lin.transpose().lazyProduct(lin) + ang.transpose().lazyProduct(ang_inertia);
    }

    // Loads of each tyre: S c + F n − N ẑ at the material point (S, F here;
    // N in set_load_columns).
    for (int i = 0; i < 2; ++i) {
        const eom_detail::WheelSlots& slot = eom_detail::kWheelSlots[i];
        const WheelGeometry<double>& w = eom_detail::wheel_of(p, i);
        for (int row = 0; row < kSpeedCount; ++row) {
            const Vec3<double>& at = pv[row][slot.material];
            J(row, slot.longitudinal) = at.dot(w.heading);
            J(row, slot.lateral) = at.dot(w.lateral);
        }
        // Tyre rows: rolling without slip at acceleration level (the
        // material point's partials), or S − S_law(N), F − F_law(N).
        const int row = slot.longitudinal;
        if (is_rigid(eom_detail::tyre_of(m, i))) {
            for (int j = 0; j < kSpeedCount; ++j) {
                J(row, j) = pv[j][slot.material].dot(w.heading);
                J(row + 1, j) = pv[j][slot.material].dot(w.lateral);
            }
        } else {
            J(row, row) = 1.0;
            J(row + 1, row + 1) = 1.0;
        }
    }

    // Fixed control: δ̈ = 0 replaces the steer row.
    if (m.control == Control::fixed) {
        J.row(kSteerRate).setZero();
        J(kSteerRate, kSteerRate) = 1.0;
    }
    // The contacts: ḧ = 0 and P̈_f·ẑ = 0.
    J(kLoadRear, kHeightRate) = 1.0;
    for (int j = 0; j < kSpeedCount; ++j) J(kLoadFront, j) = pv[j][kFrontContactRate].z();
    set_load_columns(m, k, at, J);
    return J;
}

void set_load_columns(const Model& m, const Kinematics<double>& k, const LawsAtLoads& laws, UnknownsMatrix& J) {
    // N's loads: −N ẑ at the material point and, on the wheel,
    // M_z(N) ẑ − f_w sgn(ω_s) N ρ w (MODEL.md §5); in a slipping tyre's rows
    // −∂(S_law, F_law)/∂N.
    const vehicle::Vehicle& v = *m.vehicle;
    const PartialVelocities<double>& pv = k.partials;
    const Vec3<double> z_down = Vec3<double>::UnitZ();
    for (int i = 0; i < 2; ++i) {
        const eom_detail::WheelSlots& slot = eom_detail::kWheelSlots[i];
        const vehicle::Wheel& wheel = i == 0 ? v.rear_wheel : v.front_wheel;
        const WheelGeometry<double>& w = eom_detail::wheel_of(k.pose, i);
        const tyre::TyreForces<double>& d_law = laws.d_load[i];
        const Vec3<double> moment_per_N =
            d_law.Mz_Nm * z_down - (wheel.rolling_resistance * tyre::sgn(k.speeds[slot.spin])) * w.rolling_radius * w.axis;
        J.col(slot.load).setZero();
        for (int row = 0; row < kSpeedCount; ++row) {
            J(row, slot.load) = -pv[row][slot.material].dot(z_down) + pv[row][slot.omega].dot(moment_per_N);
        }
        if (!is_rigid(eom_detail::tyre_of(m, i))) {
            J(slot.longitudinal, slot.load) = -d_law.Fx_N;
            J(slot.lateral, slot.load) = -d_law.Fy_N;
        }
    }
    // Fixed control: the steer row is δ̈ = 0.
    if (m.control == Control::fixed) J(kSteerRate, kLoadRear) = J(kSteerRate, kLoadFront) = 0.0;
}

}  // namespace steadyturn::dynamics
