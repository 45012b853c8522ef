#include "equilibrium/tyre_law_derivatives.hpp"

#include <unsupported/Eigen/AutoDiff>

#include "tyre/tyre_model.hpp"

namespace steadyturn::equilibrium {

TyreLawDerivatives tyre_law_derivatives(const tyre::Tyre& t, double slip_rad, double camber_rad, double load_N,
                                        double kappa) {
    using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, kTyreLawInputCount, 1>>;
    const Dual slip(slip_rad, kTyreLawInputCount, kLawSlip);
    const Dual load(load_N, kTyreLawInputCount, kLawLoad);
    const Dual k(kappa, kTyreLawInputCount, kLawKappa);
    const tyre::TyreForces<Dual> f = tyre::tyre_forces(t, slip, Dual(camber_rad), load, k);
    TyreLawDerivatives out;
    out.value = {f.Fx_N.value(), f.Fy_N.value(), f.Mz_Nm.value()};
    out.dFx = f.Fx_N.derivatives().transpose();
    out.dFy = f.Fy_N.derivatives().transpose();
    out.dMz = f.Mz_Nm.derivatives().transpose();
    return out;
}

}  // namespace steadyturn::equilibrium
