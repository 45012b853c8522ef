#pragma once
// The motorcycle Magic Formula of Sharp, Evangelou & Limebeer 2004 (seed 004,
// §4, eqs. (1)–(31)) with the details MODEL.md §7 settles. Header-only and
// templated on the scalar T (double or Eigen::AutoDiffScalar): every
// intermediate is stored as a T, never as `auto`, because an AutoDiff
// expression would otherwise dangle.
//
// Inputs: slip angle β = λ in rad (not tan λ), camber γ in rad, load Fz in N,
// longitudinal slip κ. Signs (MODEL.md §1): positive slip and positive camber
// give positive Fy; the pneumatic-trail part of Mz is negative for positive
// Fy, the residual part positive for positive camber. The published formulas
// give exactly that with positive C, D, B, so no sign is flipped here.
//
// Derivatives: every function is smooth in (λ, γ, Fz, κ) except
//  - |γ| in eqs. (18), (19): at γ = 0 the derivative is one-sided (right),
//    see abs_of();
//  - λ_t, λ_r of eqs. (30), (31) at κ = 0, handled in combined_slip_lambdas().
// Everything is finite at λ = κ = γ = 0.

#include <numbers>

#include "tyre/scalar_ops.hpp"
#include "tyre/tyre_forces.hpp"
#include "tyre/tyre_params.hpp"

namespace steadyturn::tyre {

// Sharp 2004 eq. (1): normalised load change, with the tyre's own Fz0
// (MODEL.md §7).
template <class T>
T mf_dfz(const MagicFormulaParams& p, const T& load_N) {
    return T((load_N - p.Fz0_N) / p.Fz0_N);
}

// The shape common to eqs. (2), (7), (15), (27):
// C·atan{B x − E (B x − atan(B x))}.
template <class T>
T mf_shape(double C, const T& B, const T& E, const T& x) {
    const T Bx = B * x;
    return T(C * atan_of(T(Bx - E * T(Bx - atan_of(Bx)))));
}

// ---------------------------------------------------------------- longitudinal

// Sharp 2004 eq. (3), × LMUX (MODEL.md §7).
template <class T>
T mf_longitudinal_peak_Dx(const MagicFormulaParams& p, const T& load_N) {
    const MFLongitudinal& c = p.longitudinal;
    return T(p.scaling.LMUX * (c.pDx1 + c.pDx2 * mf_dfz(p, load_N)) * load_N);
}

// Sharp 2004 eq. (5), × LKX (MODEL.md §7).
template <class T>
T mf_slip_stiffness_Kxk(const MagicFormulaParams& p, const T& load_N) {
    using std::exp;
    const MFLongitudinal& c = p.longitudinal;
    const T dfz = mf_dfz(p, load_N);
    return T(p.scaling.LKX * load_N * (c.pKx1 + c.pKx2 * dfz) * exp(T(c.pKx3 * dfz)));
}

// Sharp 2004 eqs. (2)–(6) with K_xκ of eq. (5) given (M_z's k shares it).
template <class T>
T mf_pure_Fx0_from(const MagicFormulaParams& p, const T& load_N, const T& kappa, const T& Kxk) {
    using std::sin;
    const MFLongitudinal& c = p.longitudinal;
    const T dfz = mf_dfz(p, load_N);
    const T Dx = mf_longitudinal_peak_Dx(p, load_N);
    const T Ex = T((c.pEx1 + c.pEx2 * dfz + c.pEx3 * dfz * dfz) * (1.0 - c.pEx4 * sgn(kappa)));  // (4)
    const T Bx = T(Kxk / (c.Cx * Dx));                                                           // (6)
    return T(Dx * sin(mf_shape(c.Cx, Bx, Ex, kappa)));                                           // (2)
}

// Sharp 2004 eqs. (2)–(6): pure longitudinal slip.
template <class T>
T mf_pure_Fx0(const MagicFormulaParams& p, const T& load_N, const T& kappa) {
    return mf_pure_Fx0_from(p, load_N, kappa, mf_slip_stiffness_Kxk(p, load_N));
}

// --------------------------------------------------------------------- lateral

// Sharp 2004 eq. (8) without its camber factor: μ_y N e^{pDy2 dfz} × LMUY,
// the same at every camber (MODEL.md §7).
template <class T>
T mf_lateral_peak_numerator(const MagicFormulaParams& p, const T& load_N) {
    using std::exp;
    const MFLateral& c = p.lateral;
    return T(p.scaling.LMUY * load_N * c.pDy1 * exp(T(c.pDy2 * mf_dfz(p, load_N))));
}

// Sharp 2004 eq. (8) from its numerator: D_y = numerator / (1 + pDy3 γ²).
template <class T>
T mf_lateral_peak_from(const MagicFormulaParams& p, const T& numerator, const T& camber_rad) {
    return T(numerator / (1.0 + p.lateral.pDy3 * camber_rad * camber_rad));
}

// Sharp 2004 eq. (8), × LMUY (MODEL.md §7).
template <class T>
T mf_lateral_peak_Dy(const MagicFormulaParams& p, const T& load_N, const T& camber_rad) {
    return mf_lateral_peak_from(p, mf_lateral_peak_numerator(p, load_N), camber_rad);
}

// Sharp 2004 eq. (10), sin[pKy2·atan(...)] as printed, × LKY (MODEL.md §7).
template <class T>
T mf_cornering_stiffness_Kya(const MagicFormulaParams& p, const T& load_N, const T& camber_rad) {
    using std::sin;
    const MFLateral& c = p.lateral;
    const T g2 = camber_rad * camber_rad;
    const T load_ratio = T(load_N / ((c.pKy3 + c.pKy4 * g2) * p.Fz0_N));
    return T(p.scaling.LKY * c.pKy1 * p.Fz0_N * sin(T(c.pKy2 * atan_of(load_ratio))) /
             (1.0 + c.pKy5 * g2));
}

// Sharp 2004 eq. (12), × LKYC (MODEL.md §7).
template <class T>
T mf_camber_stiffness_Kyg(const MagicFormulaParams& p, const T& load_N) {
    const MFLateral& c = p.lateral;
    return T(p.scaling.LKYC * (c.pKy6 + c.pKy7 * mf_dfz(p, load_N)) * load_N);
}

// Eqs. (8), (10), (11) at one camber: what F_y at that camber and M_z's
// eq. (21) share, computed once per evaluation.
template <class T>
struct MFLateralTerms {
    T Dy, Kya, By;
};

// The terms at `camber_rad` from eq. (8)'s numerator (the same at every camber).
template <class T>
MFLateralTerms<T> mf_lateral_terms(const MagicFormulaParams& p, const T& load_N, const T& camber_rad,
                                   const T& peak_numerator) {
    MFLateralTerms<T> t;
    t.Dy = mf_lateral_peak_from(p, peak_numerator, camber_rad);
    t.Kya = mf_cornering_stiffness_Kya(p, load_N, camber_rad);
    t.By = T(t.Kya / (p.lateral.Cy * t.Dy));  // (11)
    return t;
}

// Sharp 2004 eq. (11): B_y at the given camber (also what eq. (21) needs).
template <class T>
T mf_lateral_By(const MagicFormulaParams& p, const T& load_N, const T& camber_rad) {
    return mf_lateral_terms(p, load_N, camber_rad, mf_lateral_peak_numerator(p, load_N)).By;
}

// Sharp 2004 eqs. (7), (9), (13) from the terms at this camber and K_yγ of eq. (12).
template <class T>
T mf_pure_Fy0_from(const MagicFormulaParams& p, const T& slip_rad, const T& camber_rad,
                   const MFLateralTerms<T>& t, const T& Kyg) {
    using std::sin;
    const MFLateral& c = p.lateral;
    const T g2 = camber_rad * camber_rad;
    const T Ey = T(c.pEy1 + c.pEy2 * g2 + c.pEy4 * camber_rad * sgn(slip_rad));  // (9)
    const T Bg = T(Kyg / (c.Cgamma * t.Dy));                                      // (13)
    const T Eg = T(c.Egamma);
    return T(t.Dy * sin(T(mf_shape(c.Cy, t.By, Ey, slip_rad) + mf_shape(c.Cgamma, Bg, Eg, camber_rad))));  // (7)
}

// Sharp 2004 eqs. (7)–(13): pure side slip with the separate camber term.
// With camber_rad = 0 this is the "F_y0,γ=0" of eqs. (15), (28): the camber
// term is then C_γ·atan(0) = 0 (MODEL.md §7).
template <class T>
T mf_pure_Fy0(const MagicFormulaParams& p, const T& slip_rad, const T& camber_rad, const T& load_N) {
    const MFLateralTerms<T> t = mf_lateral_terms(p, load_N, camber_rad, mf_lateral_peak_numerator(p, load_N));
    return mf_pure_Fy0_from(p, slip_rad, camber_rad, t, mf_camber_stiffness_Kyg(p, load_N));
}

// -------------------------------------------------------------------- aligning

// Eqs. (18)–(22) at the actual camber; the pieces of M_zt and M_zr.
template <class T>
struct MFAligningTerms {
    T Bt, Dt, Et, SHr, Br, Dr;
};

// `By` is eq. (11)'s B_y at this camber (MFLateralTerms), which eq. (21) reads.
template <class T>
MFAligningTerms<T> mf_aligning_terms(const MagicFormulaParams& p, const T& slip_rad, const T& camber_rad,
                                     const T& load_N, const T& By) {
    using std::sqrt;
    const MFAligning& c = p.aligning;
    const T dfz = mf_dfz(p, load_N);
    const T abs_g = abs_of(camber_rad);  // one-sided derivative at γ = 0
    const T g2 = camber_rad * camber_rad;
    const T inv_sqrt = T(1.0 / sqrt(T(1.0 + slip_rad * slip_rad)));  // the literal 1/√(1+β²)
    MFAligningTerms<T> a;
    a.Bt = T((c.qBz1 + c.qBz2 * dfz) * (1.0 + c.qBz5 * abs_g + c.qBz6 * g2));                   // (18)
    a.Dt = T(p.scaling.LTR * load_N * (p.R0_m / p.Fz0_N) * (c.qDz1 + c.qDz2 * dfz) *
             (1.0 + c.qDz3 * abs_g + c.qDz4 * g2));                                               // (19)
    a.Et = T((c.qEz1 + c.qEz2 * dfz) *
             (1.0 + c.qEz5 * camber_rad * (2.0 / std::numbers::pi) * atan_of(T(a.Bt * c.Ct * slip_rad))));  // (20)
    a.SHr = T((c.qHz3 + c.qHz4 * dfz) * camber_rad);                                              // (17)
    a.Br = T(c.qBz9 + c.qBz10 * By * p.lateral.Cy);                                             // (21)
    a.Dr = T(p.scaling.LRES * load_N * p.R0_m *
             ((c.qDz8 + c.qDz9 * dfz) * camber_rad + (c.qDz10 + c.qDz11 * dfz) * camber_rad * abs_g) *
             inv_sqrt);                                                                           // (22)
    return a;
}

// ---------------------------------------------------------------- combined slip

// Sharp 2004 eqs. (30), (31): λ_t = √(β² + k²) sgn β, λ_r = √((β+S_Hr)² + k²)
// sgn(β+S_Hr), k = K_xκ κ / K_yα,γ=0. At k = 0 (κ = 0) they are exactly β and
// β + S_Hr, and those are used there: √(0 + 0) has an infinite AutoDiff
// derivative at β = κ = 0 (resp. β = −S_Hr, κ = 0). This is exact for the
// value and for ∂/∂β, and for ∂/∂κ wherever the root is not zero (k/√(...)
// · ∂k/∂κ = 0). Where it is zero, λ(κ) = |k| has a kink and the 0 used is the
// mean of its one-sided slopes; the kink does not reach M_z: at β = 0 the λ_t
// term is multiplied by F_y,γ=0 = 0, and at λ_r = 0 cos(atan(B_r λ_r)) has
// zero slope.
template <class T>
struct MFCombinedLambdas {
    T lambda_t, lambda_r;
};

template <class T>
MFCombinedLambdas<T> combined_slip_lambdas(const T& slip_rad, const T& SHr, const T& k) {
    using std::sqrt;
    const T shifted = T(slip_rad + SHr);
    if (value_of(k) == 0.0) {
        return {slip_rad, shifted};
    }
    const T k2 = k * k;
    return {T(sqrt(T(slip_rad * slip_rad + k2)) * sgn(slip_rad)),  // (30)
            T(sqrt(T(shifted * shifted + k2)) * sgn(shifted))};    // (31)
}

// Sharp 2004 eqs. (23), (24): the factor by which side slip lowers F_x.
template <class T>
T mf_longitudinal_loss(const MagicFormulaParams& p, const T& slip_rad, const T& kappa) {
    using std::cos;
    const MFCombined& c = p.combined;
    const T Bxa = T(c.rBx1 * cos_of_atan(T(c.rBx2 * kappa)));
    return T(cos(T(c.Cxa * atan_of(T(Bxa * slip_rad)))));
}

// Sharp 2004 eqs. (25), (26): the factor by which longitudinal slip lowers
// F_y (and F_y,γ=0 of eq. (28)).
template <class T>
T mf_lateral_loss(const MagicFormulaParams& p, const T& slip_rad, const T& kappa) {
    using std::cos;
    const MFCombined& c = p.combined;
    const T Byk = T(c.rBy1 * cos_of_atan(T(c.rBy2 * (slip_rad - c.rBy3))));
    return T(cos(T(c.Cyk * atan_of(T(Byk * kappa)))));
}

// Sharp 2004 eqs. (23)–(31): combined slip, always applied; pure slip is its
// κ = 0 (lateral, aligning) and λ = 0 (longitudinal) case. The terms that
// several equations read (K_xκ; D_y, K_yα, B_y at γ and at γ = 0) are
// computed once: the values are bit for bit those of the per-equation
// functions above, which compute them afresh (tests/tyre/
// magic_formula_identities_test.cpp compares the two).
template <class T>
TyreForces<T> magic_formula(const MagicFormulaParams& p, const T& slip_rad, const T& camber_rad, const T& load_N,
                            const T& kappa) {
    using std::cos;
    using std::sqrt;
    const T zero_camber = T(0.0);

    // Longitudinal loss from side slip, eqs. (23), (24).
    const T Kxk = mf_slip_stiffness_Kxk(p, load_N);
    const T Fx = T(mf_longitudinal_loss(p, slip_rad, kappa) * mf_pure_Fx0_from(p, load_N, kappa, Kxk));

    // Lateral loss from longitudinal slip, eqs. (25), (26); the same loss
    // gives F_y,γ=0 of eq. (28).
    const T lateral_loss = mf_lateral_loss(p, slip_rad, kappa);
    const T peak_numerator = mf_lateral_peak_numerator(p, load_N);
    const T Kyg = mf_camber_stiffness_Kyg(p, load_N);
    const MFLateralTerms<T> cambered = mf_lateral_terms(p, load_N, camber_rad, peak_numerator);
    const MFLateralTerms<T> upright = mf_lateral_terms(p, load_N, zero_camber, peak_numerator);
    const T Fy = T(lateral_loss * mf_pure_Fy0_from(p, slip_rad, camber_rad, cambered, Kyg));
    const T Fy_no_camber = T(lateral_loss * mf_pure_Fy0_from(p, slip_rad, zero_camber, upright, Kyg));

    // Aligning moment, eqs. (27)–(31).
    const MFAligningTerms<T> a = mf_aligning_terms(p, slip_rad, camber_rad, load_N, cambered.By);
    const T k = T(Kxk * kappa / upright.Kya);
    const MFCombinedLambdas<T> lam = combined_slip_lambdas(slip_rad, a.SHr, k);
    // E_t of eq. (20) keeps β, not λ_t, also in (27) (MODEL.md §7).
    const T Mzt = T(-a.Dt * cos(mf_shape(p.aligning.Ct, a.Bt, a.Et, lam.lambda_t)) /
                    sqrt(T(1.0 + slip_rad * slip_rad)) * Fy_no_camber);  // (27)
    const T Mzr = T(a.Dr * cos_of_atan(T(a.Br * lam.lambda_r)));         // (29)
    return {Fx, Fy, T(Mzt + Mzr)};
}

}  // namespace steadyturn::tyre
