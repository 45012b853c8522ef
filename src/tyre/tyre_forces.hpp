#pragma once
// What every tyre model returns (MODEL.md §1, §7): the force and the moment
// about the road normal that the road applies to the wheel at the contact
// point, in the wheel's road-plane axes (x along the heading c, y along n,
// z down).

namespace steadyturn::tyre {

template <class T>
struct TyreForces {
    T Fx_N;   // S: longitudinal force, positive driving
    T Fy_N;   // F: lateral force, positive towards +n (into a right turn)
    T Mz_Nm;  // moment about +z (down); positive yaws the heading towards +y
};

}  // namespace steadyturn::tyre
