// Cossalter's linear tyre (MODEL.md §7) and the model dispatch of
// tyre_forces(): the formula term by term, and rigid tyres giving zeros.

#include <gtest/gtest.h>

#include "tyre/tyre_model.hpp"

namespace steadyturn::test {
namespace {

tyre::Tyre linear_tyre() {
    tyre::Tyre t;
    t.kind = tyre::TyreModelKind::linear;
    t.linear.slip_stiffness_per_rad = 15.0;
    t.linear.camber_stiffness_per_rad = 0.8;
    t.linear.kappa_stiffness = 20.0;
    t.linear.pneumatic_trail_m = 0.03;
    t.linear.twisting_m_per_rad = 0.01;
    return t;
}

TEST(LinearTyre, ForcesAreProportionalToLoadSlipAndCamber) {
    const tyre::Tyre t = linear_tyre();
    const double N = 1000.0, slip = 0.02, camber = 0.5, kappa = 0.01;
    const tyre::TyreForces<double> f = tyre::tyre_forces(t, slip, camber, N, kappa);
    // F = N (k_λ λ + k_γ γ) = 1000 (15·0.02 + 0.8·0.5) = 700 N
    EXPECT_DOUBLE_EQ(f.Fy_N, 700.0);
    // S = N k_κ κ = 1000·20·0.01 = 200 N
    EXPECT_DOUBLE_EQ(f.Fx_N, 200.0);
    // M_z = −t_p F + k_tw γ N = −0.03·700 + 0.01·0.5·1000 = −21 + 5 = −16 Nm
    EXPECT_DOUBLE_EQ(f.Mz_Nm, -16.0);
}

TEST(TyreModel, RigidTyreHasNoForceLaw) {
    tyre::Tyre t;
    t.kind = tyre::TyreModelKind::rigid;
    const tyre::TyreForces<double> f = tyre::tyre_forces(t, 0.1, 0.5, 1000.0, 0.1);
    EXPECT_EQ(f.Fx_N, 0.0);
    EXPECT_EQ(f.Fy_N, 0.0);
    EXPECT_EQ(f.Mz_Nm, 0.0);
}

}  // namespace
}  // namespace steadyturn::test
