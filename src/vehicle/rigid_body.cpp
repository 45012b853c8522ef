#include "vehicle/rigid_body.hpp"

#include <cassert>

namespace steadyturn::vehicle {

RigidBody combine(std::span<const RigidBody> parts) {
    RigidBody total;
    for (const auto& part : parts) {
        total.mass_kg += part.mass_kg;
        total.centre_m += part.mass_kg * part.centre_m;
    }
    assert(total.mass_kg > 0.0);
    total.centre_m /= total.mass_kg;
    for (const auto& part : parts) {
        const Eigen::Vector3d d = part.centre_m - total.centre_m;
        total.inertia_kgm2 += part.inertia_kgm2 +
            part.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    return total;
}

}  // namespace steadyturn::vehicle
