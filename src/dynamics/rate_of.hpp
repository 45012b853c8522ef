#pragma once
// ẋ (MODEL.md §12) from the kinematics and the solved unknowns, laid out as
// the model's state; templated on the scalars of dynamics/motion.hpp so that
// every route to A (dynamics/state_derivative.hpp) differentiates it.

#include "dynamics/equations_of_motion.hpp"

namespace steadyturn::dynamics {

template <class S, class P>
DynState<S> rate_of(const Model& m, const Kinematics<S, P>& k, const Unknowns<S>& z) {
    const StateLayout& L = m.layout;
    DynState<S> rate(L.size);
    auto put = [&](Component c, const S& value) {
        if (L.has(c)) rate[L.at(c)] = value;
    };
    put(kRoll, k.speeds[kRollRate]);
    put(kSteer, k.speeds[kSteerRate]);
    put(kRollRateState, z[kRollRate]);
    put(kSteerRateState, z[kSteerRate]);
    put(kForwardState, z[kForward]);
    put(kSidewaysState, z[kSideways]);
    put(kYawRateState, z[kYawRate]);
    put(kRearSpinState, z[kRearSpin]);
    put(kFrontSpinState, z[kFrontSpin]);
    // MODEL.md §12: σ dλ′/dt = |u_c| (λ − λ′), σ at the current load.
    const std::array<Component, 2> lag{kRearLag, kFrontLag};
    for (int i = 0; i < 2; ++i) {
        if (!L.has(lag[i])) continue;
        const tyre::Tyre& t = eom_detail::tyre_of(m, i);
        const WheelGeometry<P>& w = eom_detail::wheel_of(k.pose, i);
        const S sigma = relaxation_length<S>(t, z[eom_detail::kWheelSlots[i].load], S(w.camber), k.contact_speed[i]);
        rate[L.at(lag[i])] = k.contact_speed[i] * (k.slip[i] - k.force_slip[i]) / sigma;
    }
    return rate;
}

}  // namespace steadyturn::dynamics
