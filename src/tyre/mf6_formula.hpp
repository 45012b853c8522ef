#pragma once
// The MF-Tyre 6.1 / 6.2 steady-state equations of Besselink, Schmeitz &
// Pacejka 2010 (Vehicle System Dynamics 48 S1, appendix) as MFeval 4.3.1
// evaluates them in useMode 211: no limit checks, α* = α and γ* = γ, no turn
// slip (every ζ = 1), digressive friction factor A_μ = 1 and no speed decay
// of friction (λ*_μ = λ'_μ = λ_μ). Equation numbers are those of Pacejka,
// Tire and Vehicle Dynamics, 3rd ed. (2012), §4.3.2 (4.E1)–(4.E78), which the
// paper's appendix repeats; where the paper and the book differ the paper is
// followed, as MFeval does, and the line says so (A54)–(A60). docs/tir.md
// lists the differences from the book.
//
// Everything below `mf6_iso_*` is in the file's own axis system, ISO-W
// (x forward, y left, z up; +α gives −F_y). mf6_tyre_forces() at the end maps
// onto MODEL.md §1. Templated on the scalar like magic_formula.hpp, every
// intermediate stored as a T.
//
// Inputs: α (rad), γ (rad), F_z (N), κ. The forward speed enters only M_y
// (A48) and cos α' of (4.E6), which for a rolling tyre is cos α: the
// steady-state F_x, F_y, M_z here do not depend on speed.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tyre/mf6_params.hpp"
#include "tyre/scalar_ops.hpp"
#include "tyre/tyre_forces.hpp"

namespace steadyturn::tyre {

// Pacejka 2012 (4.E6a): the small number that keeps B = K/(C D + ε sgn D) and
// K'_yα = K_yα + ε sgn K_yα finite at zero load; MFeval's value.
inline constexpr double kMF6Epsilon = 1e-6;

// The inputs of the equations after the validity ranges are applied.
template <class T>
struct MF6Inputs {
    T alpha, gamma, Fz, kappa;
};

// x clamped to [lo, hi] by value; a clamped input has zero derivative.
template <class T>
T clamp_to(const T& x, double lo, double hi) {
    if (value_of(x) < lo) return T(lo);
    if (value_of(x) > hi) return T(hi);
    return x;
}

// TirRangeMode::clamp clamps the four inputs into the file's ranges (as
// MFeval's useMode 1xx does with its limit checks); the other modes pass
// them through (error mode is enforced by the caller, see io/tir_ranges).
template <class T>
MF6Inputs<T> mf6_inputs(const MF6Params& p, const T& alpha, const T& gamma, const T& Fz, const T& kappa) {
    if (p.range_mode != TirRangeMode::clamp) return {alpha, gamma, Fz, kappa};
    const MF6Ranges& r = p.ranges;
    return {clamp_to(alpha, r.ALPMIN, r.ALPMAX), clamp_to(gamma, r.CAMMIN, r.CAMMAX), clamp_to(Fz, r.FZMIN, r.FZMAX),
            clamp_to(kappa, r.KPUMIN, r.KPUMAX)};
}

// C atan{B x − E (B x − atan(B x))}, the argument of every sine and cosine.
template <class T>
T mf6_shape(const T& C, const T& B, const T& E, const T& x) {
    const T Bx = T(B * x);
    return T(C * atan_of(T(Bx - E * T(Bx - atan_of(Bx)))));
}

// (4.E1), (4.E2a), (4.E2b): scaled nominal load, load and pressure increments.
struct MF6Basic {
    double Fz0_scaled;  // F'_z0 = λ_Fz0 F_z0
    double dpi;         // dp_i = (p_i − p_i0)/p_i0
};
inline MF6Basic mf6_basic(const MF6Params& p) {
    return {p.model.FNOMIN * p.scaling.LFZO, (p.model.INFLPRES - p.model.NOMPRES) / p.model.NOMPRES};
}

template <class T>
T mf6_dfz(const MF6Basic& b, const T& Fz) {
    return T((Fz - b.Fz0_scaled) / b.Fz0_scaled);
}

// ---------------------------------------------------------------- pure F_x0

template <class T>
struct MF6PureLongitudinal {
    T Fx0, Kxk;
};

// (4.E9)–(4.E18).
template <class T>
MF6PureLongitudinal<T> mf6_iso_pure_Fx0(const MF6Params& p, const MF6Basic& b, const MF6Inputs<T>& in) {
    using std::exp;
    using std::sin;
    const MF6Longitudinal& c = p.longitudinal;
    const MF6Scaling& s = p.scaling;
    const T dfz = mf6_dfz(b, in.Fz);
    const double dpi = b.dpi;
    const T Cx = T(c.PCX1 * s.LCX);                                                               // (4.E11)
    const T mux = T((c.PDX1 + c.PDX2 * dfz) * (1.0 + c.PPX3 * dpi + c.PPX4 * dpi * dpi) *
                    (1.0 - c.PDX3 * in.gamma * in.gamma) * s.LMUX);                                // (4.E13)
    const T Dx = T(mux * in.Fz);                                                                  // (4.E12)
    const T Kxk = T(in.Fz * (c.PKX1 + c.PKX2 * dfz) * exp(T(c.PKX3 * dfz)) *
                    (1.0 + c.PPX1 * dpi + c.PPX2 * dpi * dpi) * s.LKX);                            // (4.E15)
    const T Bx = T(Kxk / (Cx * Dx + kMF6Epsilon * sgn(Dx)));                                      // (4.E16)
    const T SHx = T((c.PHX1 + c.PHX2 * dfz) * s.LHX);                                             // (4.E17)
    const T SVx = T(in.Fz * (c.PVX1 + c.PVX2 * dfz) * s.LVX * s.LMUX);                            // (4.E18)
    const T kappa_x = T(in.kappa + SHx);                                                          // (4.E10)
    const T Ex = T((c.PEX1 + c.PEX2 * dfz + c.PEX3 * dfz * dfz) * (1.0 - c.PEX4 * sgn(kappa_x)) * s.LEX);  // (4.E14)
    return {T(Dx * sin(mf6_shape(Cx, Bx, Ex, kappa_x)) + SVx), Kxk};                             // (4.E9)
}

// ---------------------------------------------------------------- pure F_y0

template <class T>
struct MF6PureLateral {
    T Fy0, muy, Kya, By, Cy, SHy, SVy;
};

// (4.E19)–(4.E30) at the given camber (MF 6.1/6.2 branch of (4.E27), ζ = 1).
template <class T>
MF6PureLateral<T> mf6_iso_pure_Fy0(const MF6Params& p, const MF6Basic& b, const T& alpha, const T& gamma,
                                   const T& Fz) {
    using std::sin;
    const MF6Lateral& c = p.lateral;
    const MF6Scaling& s = p.scaling;
    const T dfz = mf6_dfz(b, Fz);
    const double dpi = b.dpi;
    const T g2 = T(gamma * gamma);
    const T Kya = T(c.PKY1 * b.Fz0_scaled * (1.0 + c.PPY1 * dpi) * (1.0 - c.PKY3 * abs_of(gamma)) *
                    sin(T(c.PKY4 * atan_of(T((Fz / b.Fz0_scaled) /
                                               ((c.PKY2 + c.PKY5 * g2) * (1.0 + c.PPY2 * dpi)))))) *
                    s.LKY);                                                                        // (4.E25)
    const T SVyg = T(Fz * (c.PVY3 + c.PVY4 * dfz) * gamma * s.LKYC * s.LMUY);                      // (4.E28)
    const T Kyg0 = T(Fz * (c.PKY6 + c.PKY7 * dfz) * (1.0 + c.PPY5 * dpi) * s.LKYC);                // (4.E30)
    const T SHy = T((c.PHY1 + c.PHY2 * dfz) * s.LHY +
                    (Kyg0 * gamma - SVyg) / (Kya + kMF6Epsilon * sgn(Kya)));                       // (4.E27)
    const T SVy = T(Fz * (c.PVY1 + c.PVY2 * dfz) * s.LVY * s.LMUY + SVyg);                        // (4.E29)
    const T alpha_y = T(alpha + SHy);                                                             // (4.E20)
    const T Cy = T(c.PCY1 * s.LCY);                                                               // (4.E21)
    const T muy = T((c.PDY1 + c.PDY2 * dfz) * (1.0 + c.PPY3 * dpi + c.PPY4 * dpi * dpi) * (1.0 - c.PDY3 * g2) *
                    s.LMUY);                                                                       // (4.E23)
    const T Dy = T(muy * Fz);                                                                     // (4.E22)
    const T Ey = T((c.PEY1 + c.PEY2 * dfz) * (1.0 + c.PEY5 * g2 - (c.PEY3 + c.PEY4 * gamma) * sgn(alpha_y)) *
                   s.LEY);                                                                         // (4.E24)
    const T By = T(Kya / (Cy * Dy + kMF6Epsilon * sgn(Dy)));                                      // (4.E26)
    return {T(Dy * sin(mf6_shape(Cy, By, Ey, alpha_y)) + SVy), muy, Kya, By, Cy, SHy, SVy};      // (4.E19)
}

// ------------------------------------------------------------ combined slip

// The weighting function of (4.E51)/(4.E59), cos{C atan[B x − E(B x − atan(B x))]}
// normalised by its value at x = S_H, the shift ((4.E52)/(4.E60)).
template <class T>
T mf6_weighting(const T& C, const T& B, const T& E, const T& SH, const T& x) {
    using std::cos;
    return T(cos(mf6_shape(C, B, E, x)) / cos(mf6_shape(C, B, E, SH)));
}

// (4.E50)–(4.E57): F_x = G_xα F_x0.
template <class T>
T mf6_iso_Gxa(const MF6Params& p, const MF6Basic& b, const MF6Inputs<T>& in) {
    using std::cos;
    const MF6Longitudinal& c = p.longitudinal;
    const T dfz = mf6_dfz(b, in.Fz);
    const T Cxa = T(c.RCX1);                                                                    // (4.E55)
    const T Exa = T(c.REX1 + c.REX2 * dfz);                                                     // (4.E56)
    const T SHxa = T(c.RHX1);                                                                   // (4.E57)
    const T Bxa = T((c.RBX1 + c.RBX3 * in.gamma * in.gamma) * cos_of_atan(T(c.RBX2 * in.kappa)) *
                    p.scaling.LXAL);                                                            // (4.E54)
    return mf6_weighting(Cxa, Bxa, Exa, SHxa, T(in.alpha + SHxa));                              // (4.E51)–(4.E53)
}

template <class T>
struct MF6LateralWeighting {
    T Gyk, SVyk;
};

// (4.E58)–(4.E67): F_y = G_yκ F_y0 + S_Vyκ; μ_y is that of (4.E23) at the
// actual camber.
template <class T>
MF6LateralWeighting<T> mf6_iso_Gyk(const MF6Params& p, const MF6Basic& b, const MF6Inputs<T>& in, const T& muy) {
    using std::cos;
    using std::sin;
    const MF6Lateral& c = p.lateral;
    const T dfz = mf6_dfz(b, in.Fz);
    const T DVyk = T(muy * in.Fz * (c.RVY1 + c.RVY2 * dfz + c.RVY3 * in.gamma) *
                     cos_of_atan(T(c.RVY4 * in.alpha)));                                         // (4.E67)
    const T SVyk = T(DVyk * sin(T(c.RVY5 * atan_of(T(c.RVY6 * in.kappa)))) * p.scaling.LVYKA);    // (4.E66)
    const T SHyk = T(c.RHY1 + c.RHY2 * dfz);                                                      // (4.E65)
    const T Eyk = T(c.REY1 + c.REY2 * dfz);                                                       // (4.E64)
    const T Cyk = T(c.RCY1);                                                                      // (4.E63)
    const T Byk = T((c.RBY1 + c.RBY4 * in.gamma * in.gamma) * cos_of_atan(T(c.RBY2 * (in.alpha - c.RBY3))) *
                    p.scaling.LYKA);                                                              // (4.E62)
    return {mf6_weighting(Cyk, Byk, Eyk, SHyk, T(in.kappa + SHyk)), SVyk};                        // (4.E59)–(4.E61)
}

// (A54), (A55): the equivalent slip angle sqrt(x² + (K_xκ/K'_yα)² κ²) sgn x.
// At κ = 0 it is exactly x, and x is returned there: the root's AutoDiff
// derivative is infinite at x = κ = 0 (as in magic_formula.hpp's
// combined_slip_lambdas, whose comment gives the reasoning).
template <class T>
T mf6_equivalent_slip(const T& x, const T& k) {
    using std::sqrt;
    if (value_of(k) == 0.0) return x;
    return T(sqrt(T(x * x + k * k)) * sgn(x));
}

// ------------------------------------------------------------------- forces

// F_x, F_y, M_z in ISO-W, combined slip (pure slip is κ = 0 resp. α = 0).
template <class T>
TyreForces<T> mf6_iso_forces(const MF6Params& p, const MF6Inputs<T>& in) {
    using std::cos;
    const MF6Basic b = mf6_basic(p);
    const MF6Aligning& q = p.aligning;
    const MF6Scaling& s = p.scaling;
    const double R0 = p.model.UNLOADED_RADIUS;
    const T dfz = mf6_dfz(b, in.Fz);
    const T zero = T(0.0);

    const MF6PureLongitudinal<T> x0 = mf6_iso_pure_Fx0(p, b, in);
    const T Fx = T(mf6_iso_Gxa(p, b, in) * x0.Fx0);                                        // (4.E50)

    const MF6PureLateral<T> y0 = mf6_iso_pure_Fy0(p, b, in.alpha, in.gamma, in.Fz);
    const MF6LateralWeighting<T> gy = mf6_iso_Gyk(p, b, in, y0.muy);
    const T Fy = T(gy.Gyk * y0.Fy0 + gy.SVyk);                                             // (4.E58)

    // Aligning moment, (4.E31)–(4.E47) for the pieces, (4.E71)–(4.E75) combined.
    const T Kya_prime = T(y0.Kya + kMF6Epsilon * sgn(y0.Kya));                              // (4.E39)
    const T SHf = T(y0.SHy + y0.SVy / Kya_prime);                                          // (4.E38)
    const T alpha_r = T(in.alpha + SHf);                                                   // (4.E37)
    const T SHt = T(q.QHZ1 + q.QHZ2 * dfz + (q.QHZ3 + q.QHZ4 * dfz) * in.gamma);            // (4.E35)
    const T alpha_t = T(in.alpha + SHt);                                                   // (4.E34)
    // (A58): QBZ4 γ + QBZ5 |γ| (the book's (4.E40) has QBZ6 γ² instead of QBZ4 γ).
    const T Bt = T((q.QBZ1 + q.QBZ2 * dfz + q.QBZ3 * dfz * dfz) *
                   (1.0 + q.QBZ4 * in.gamma + q.QBZ5 * abs_of(in.gamma)) * s.LKY / s.LMUY);
    const T Ct = T(q.QCZ1);                                                                // (4.E41)
    // (A60): QDZ3 γ (the book's (4.E43) has QDZ3 |γ|).
    const T Dt = T((q.QDZ1 + q.QDZ2 * dfz) * (1.0 - q.PPZ1 * b.dpi) *
                   (1.0 + q.QDZ3 * in.gamma + q.QDZ4 * in.gamma * in.gamma) * in.Fz * (R0 / b.Fz0_scaled) * s.LTR);
    // (4.E44)
    const T Et = T((q.QEZ1 + q.QEZ2 * dfz + q.QEZ3 * dfz * dfz) *
                   (1.0 + (q.QEZ4 + q.QEZ5 * in.gamma) * (2.0 / std::numbers::pi) * atan_of(T(Bt * Ct * alpha_t))));
    const T Br = T(q.QBZ9 * s.LKY / s.LMUY + q.QBZ10 * y0.By * y0.Cy);                      // (4.E45)
    const T Cr = T(1.0);                                                                   // (4.E46), ζ7 = 1
    const T Dr = T(in.Fz * R0 *
                   ((q.QDZ6 + q.QDZ7 * dfz) * s.LRES +
                    ((q.QDZ8 + q.QDZ9 * dfz) * (1.0 + q.PPZ2 * b.dpi) + (q.QDZ10 + q.QDZ11 * dfz) * abs_of(in.gamma)) *
                        in.gamma * s.LKZC) *
                   s.LMUY * cos(in.alpha));                                                // (4.E47), V_cx > 0
    const T k_eq = T(x0.Kxk / Kya_prime * in.kappa);
    const T alpha_r_eq = mf6_equivalent_slip(alpha_r, k_eq);                                // (A54)
    const T alpha_t_eq = mf6_equivalent_slip(alpha_t, k_eq);                                // (A55)
    // (A56): F_y / F_z0 with the unscaled F_z0 (the book's (4.E76) has F'_z0).
    const T s_arm = T(R0 * (q.SSZ1 + q.SSZ2 * (Fy / p.model.FNOMIN) + (q.SSZ3 + q.SSZ4 * dfz) * in.gamma) * s.LS);
    const T Mzr = T(Dr * cos(T(Cr * atan_of(T(Br * alpha_r_eq)))));                         // (4.E75)
    // (4.E74): F'_y = G_yκ F_y0 at γ = 0; G_yκ keeps the actual camber (as MFeval, to match TNO).
    const MF6PureLateral<T> y0_flat = mf6_iso_pure_Fy0(p, b, in.alpha, zero, in.Fz);
    const T Fy_prime = T(gy.Gyk * y0_flat.Fy0);
    // (4.E73) with cos α' = cos α (rolling, V_cx > 0), × λ_Fz0 as MFeval (to match TNO).
    const T t = T(Dt * cos(mf6_shape(Ct, Bt, Et, alpha_t_eq)) * cos(in.alpha) * s.LFZO);
    return {Fx, Fy, T(-t * Fy_prime + Mzr + s_arm * Fx)};                                 // (4.E71), (4.E72)
}

// ----------------------------------------------------------- M_x and M_y

// Overturning moment in ISO-W: the TNO definition MFeval uses (Besselink
// 2010 (A47)), given the combined F_y (ISO) of the same inputs.
inline double mf6_iso_Mx(const MF6Params& p, const MF6Inputs<double>& in, double Fy_iso) {
    const MF6Overturning& q = p.overturning;
    const MF6Scaling& s = p.scaling;
    const double R0 = p.model.UNLOADED_RADIUS;
    const double Fz0 = p.model.FNOMIN;
    const double dpi = mf6_basic(p).dpi;
    const double g = in.gamma;
    return R0 * in.Fz * s.LMX *
               (q.QSX1 * s.LVMX - q.QSX2 * g * (1.0 + q.PPMX1 * dpi) + q.QSX3 * Fy_iso / Fz0 +
                q.QSX4 * std::cos(q.QSX5 * std::atan(std::pow(q.QSX6 * in.Fz / Fz0, 2))) *
                    std::sin(q.QSX7 * g + q.QSX8 * std::atan(q.QSX9 * Fy_iso / Fz0)) +
                q.QSX10 * std::atan(q.QSX11 * in.Fz / Fz0) * g) +
           R0 * s.LMX * (Fy_iso * (q.QSX13 + q.QSX14 * std::abs(g)) - in.Fz * q.QSX12 * g * std::abs(g));
}

// Rolling resistance moment in ISO-W at forward speed V_cx > 0, Besselink
// 2010 (A48) (the book's (4.E70) has F_z for F_z0 in front and the opposite
// sign), given the combined F_x of the same inputs. The low-speed blend
// MFeval applies near κ = −1 (a locked wheel) is not modelled.
inline double mf6_iso_My(const MF6Params& p, const MF6Inputs<double>& in, double Fx, double speed_mps) {
    const MF6Rolling& q = p.rolling;
    const double Fz0 = p.model.FNOMIN;
    const double v = speed_mps / p.model.LONGVL;
    return -p.model.UNLOADED_RADIUS * Fz0 * p.scaling.LMY *
           (q.QSY1 + q.QSY2 * Fx / Fz0 + q.QSY3 * std::abs(v) + q.QSY4 * std::pow(v, 4) +
            (q.QSY5 + q.QSY6 * in.Fz / Fz0) * in.gamma * in.gamma) *
           std::pow(in.Fz / Fz0, q.QSY7) * std::pow(p.model.INFLPRES / p.model.NOMPRES, q.QSY8);
}

// --------------------------------------------------- MODEL.md §1 convention

// The .tir tyre in MODEL.md §1 axes (x along the heading, y towards +n, z
// down). ISO-W → MODEL.md: λ = α, γ = γ_ISO, κ = κ; F_x = F_x,ISO,
// F_y = −F_y,ISO, M_z = −M_z,ISO (docs/tir.md). TYRESIDE is ignored, as
// MFeval ignores it.
template <class T>
TyreForces<T> mf6_tyre_forces(const MF6Params& p, const T& slip_rad, const T& camber_rad, const T& load_N,
                              const T& kappa) {
    const TyreForces<T> iso = mf6_iso_forces(p, mf6_inputs(p, slip_rad, camber_rad, load_N, kappa));
    return {iso.Fx_N, T(-iso.Fy_N), T(-iso.Mz_Nm)};
}

// M_x and M_y in MODEL.md §1 axes: M_x = M_x,ISO (about the heading),
// M_y = −M_y,ISO (about the spin axis w, which points right): the rolling
// resistance moment is then positive, opposing the negative spin of forward
// rolling.
struct TyreOtherMoments {
    double Mx_Nm, My_Nm;
};
inline TyreOtherMoments mf6_other_moments(const MF6Params& p, double slip_rad, double camber_rad, double load_N,
                                          double kappa, double speed_mps) {
    const MF6Inputs<double> in = mf6_inputs(p, slip_rad, camber_rad, load_N, kappa);
    const TyreForces<double> iso = mf6_iso_forces(p, in);
    return {mf6_iso_Mx(p, in, iso.Fy_N), -mf6_iso_My(p, in, iso.Fx_N, speed_mps)};
}

}  // namespace steadyturn::tyre
