#pragma once
// The independent checks of a solved point, MODEL.md §9. They start from the
// *reported* quantities (turn centre, Ω, spins, N, F, S, M_z, τ, T_d) and
// rebuild velocities, angular momenta and loads by their own route, so an
// error in the residual's assembly shows here instead of cancelling.

#include "vehicle/configuration.hpp"
#include "vehicle/vehicle.hpp"

namespace steadyturn::equilibrium {

struct ReportedWheel {
    double load_N, lateral_N, longitudinal_N, aligning_Nm, spin_radps;
};

struct ReportedState {
    Eigen::Vector3d turn_centre_m;
    double yaw_rate_radps;
    ReportedWheel rear, front;
    double steer_torque_Nm;
    double drive_torque_Nm;
};

struct CheckResult {
    double force_rel;        // |Σ F − m a_G| / (m g), total mass centre
    double moment_rel;       // |Σ M_G − dH_tot/dt| / (m g p), about the total mass centre
    double power_rel;        // |Σ P| / Σ |P|
    double steer_torque_Nm;  // τ (front assembly) − τ (rear assembly)
};

CheckResult independent_checks(const vehicle::Vehicle& v, const vehicle::Configuration& c,
                               const ReportedState& s);

}  // namespace steadyturn::equilibrium
