#pragma once
// A rigid body in the nominal configuration (MODEL.md §2): upright, zero
// steer, world axes (x forward, y right, z down), origin at the rear contact.

#include <Eigen/Dense>
#include <span>

namespace steadyturn::vehicle {

struct RigidBody {
    double mass_kg = 0.0;
    Eigen::Vector3d centre_m = Eigen::Vector3d::Zero();
    // Inertia matrix about the body's own mass centre, nominal axes, in the
    // entry convention of H = I ω (I_xz entry = −∫ x z dm), MODEL.md §2.
    Eigen::Matrix3d inertia_kgm2 = Eigen::Matrix3d::Zero();
};

// Combines parts (frame, engine, rider, ...) into one body: total mass, common
// mass centre, and the inertia about it by the parallel-axis theorem,
// I = Σ [I_i + m_i (|d_i|² 1 − d_i d_iᵀ)], d_i = c_i − c. A span: every
// configuration combines the rear frame with the posed rider, and a
// vector there cost an allocation each time.
RigidBody combine(std::span<const RigidBody> parts);

}  // namespace steadyturn::vehicle
