#include "equilibrium/tyre_law_derivatives.hpp"

#include <unsupported/Eigen/AutoDiff>

#include "tyre/tyre_model.hpp"

namespace steadyturn::equilibrium {
namespace {
using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, kTyreLawInputCount, 1>>;
}  // namespace

TyreLawDerivatives tyre_law_derivatives(const tyre::Tyre& t, double slip_rad, double camber_rad, double load_N,
                                        double kappa) {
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

TyreLawSlopes tyre_law_slopes(const tyre::Tyre& t, double slip_rad, double camber_rad, double load_N, double kappa) {
    if (t.kind != tyre::TyreModelKind::magic_formula) {
        const TyreLawDerivatives d = tyre_law_derivatives(t, slip_rad, camber_rad, load_N, kappa);
        return {d.dFy[kLawSlip], d.dFx[kLawKappa]};
    }
    // F_y = loss(λ, κ) F_y0 and F_x = loss(λ, κ) F_x0 (Sharp 2004 eqs.
    // (23)–(26)), by the same functions tyre::magic_formula uses, each
    // differentiated in one direction only: F_y along λ, F_x along κ; M_z is
    // not needed. Forward-mode dual numbers never mix directions, so each
    // slope is bit for bit the component tyre_law_derivatives computes.
    using Dual1 = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
    const tyre::MagicFormulaParams& p = t.magic;
    const Dual1 camber(camber_rad);
    const Dual1 load(load_N);
    double dFy_dslip;
    {
        const Dual1 slip(slip_rad, 1, 0);
        const Dual1 k(kappa);
        const Dual1 Fy = Dual1(tyre::mf_lateral_loss(p, slip, k) * tyre::mf_pure_Fy0(p, slip, camber, load));
        dFy_dslip = Fy.derivatives()[0];
    }
    double dFx_dkappa;
    {
        const Dual1 slip(slip_rad);
        const Dual1 k(kappa, 1, 0);
        const Dual1 Fx = Dual1(tyre::mf_longitudinal_loss(p, slip, k) * tyre::mf_pure_Fx0(p, load, k));
        dFx_dkappa = Fx.derivatives()[0];
    }
    return {dFy_dslip, dFx_dkappa};
}

}  // namespace steadyturn::equilibrium
