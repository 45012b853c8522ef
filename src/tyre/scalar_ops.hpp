#pragma once
// Elementary functions that the tyre formulas need and that must work both
// for double and for Eigen::AutoDiffScalar, so that the equilibrium can
// differentiate through the tyre laws. Eigen 3.4's AutoDiff module has no
// atan, and std::abs / a sign function on an AutoDiffScalar would need the
// AutoDiff header here; these helpers compare *values* only, so no branch ever
// depends on a derivative.

#include <cmath>
#include <concepts>

namespace steadyturn::tyre {

// An Eigen::AutoDiffScalar-like number: a value and a derivative vector.
template <class T>
concept DualNumber = requires(T x) {
    x.value();
    x.derivatives();
};

template <class T>
double value_of(const T& x) {
    if constexpr (DualNumber<T>) {
        return x.value();
    } else {
        return static_cast<double>(x);
    }
}

// sgn(0) = +1 (MODEL.md §7): the Magic Formula needs a two-valued sign.
template <class T>
double sgn(const T& x) {
    return value_of(x) < 0.0 ? -1.0 : 1.0;
}

// |x|. At x = 0 the derivative is the right-hand one (+x'), the only choice
// that keeps |x| differentiable from the side of positive arguments.
template <class T>
T abs_of(const T& x) {
    return value_of(x) < 0.0 ? T(-x) : x;
}

// atan(x), d atan(x) = dx / (1 + x²). At x = ±0 that is x itself, value
// (atan keeps the sign of zero) and derivatives (× 1/(1 + 0) = 1) bit for
// bit, without the call: the Magic Formula's camber terms at γ = 0 and its
// κ terms at κ = 0 take it.
template <class T>
T atan_of(const T& x) {
    if (value_of(x) == 0.0) return x;
    if constexpr (DualNumber<T>) {
        const double v = x.value();
        T result = x;
        result.value() = std::atan(v);
        result.derivatives() *= 1.0 / (1.0 + v * v);
        return result;
    } else {
        return std::atan(x);
    }
}

// cos(atan x) = 1/√(1 + x²), exactly: atan x lies in (−π/2, π/2), where
// cos > 0. One square root for an arctangent and a cosine (Sharp 2004 eqs.
// (23), (25), (29); Pacejka 2012 (4.E54), (4.E62), (4.E67)), and closer
// to the exact value for large |x|, where cos(atan x) ≈ 1/x inherits atan's
// rounding near π/2. At x = 0 it is 1 with slope 0, as cos(atan x). The
// square root is found by argument-dependent lookup for an AutoDiffScalar.
template <class T>
T cos_of_atan(const T& x) {
    using std::sqrt;
    return T(1.0 / sqrt(T(1.0 + x * x)));
}

}  // namespace steadyturn::tyre
