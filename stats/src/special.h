#pragma once
// Internal special functions used by the distributions and the likelihoods.

namespace elaston::stats::detail {

constexpr double kSqrtPi = 1.77245385090551602730;
constexpr double kGamma32 = 0.88622692545275801365;     // Gamma(3/2) = sqrt(pi)/2
constexpr double kLnGamma32 = -0.12078223763524522234;  // ln Gamma(3/2)
constexpr double kZeta32 = 2.61237534868548834335;      // zeta(3/2) = Li_{3/2}(1)

/// ln(e^y - 1) for y > 0, never forming e^y: y + ln(-expm1(-y)) (accurate for tiny and huge y alike).
double lnExpm1(double y);

/// 1/(e^w - 1) - 1/w for w >= 0 (the Bose factor with its pole removed; -1/2 at w = 0). Smooth.
double boseMinusPole(double w);

/// Regularised incomplete gamma functions of order 3/2, closed forms (no GSL call in the hot path):
/// Q(3/2, y) = erfc(sqrt y) + 2 sqrt(y / pi) e^-y,  P = 1 - Q (series for y < 1, no cancellation).
double gammaQ32(double y);
double gammaP32(double y);

/// ln Gamma(a, y) (upper incomplete gamma, not regularised) for a > 0, y >= 0, with no underflow for
/// large y. Throws NumericalError if GSL fails.
double logUpperGamma(double a, double y);

/// ln Gamma(a) through GSL with the status checked.
double lnGamma(double a);

/// Digamma psi(x) (order 0) and trigamma psi'(x) (order 1) for x > 0, through GSL with the status checked
/// (NumericalError naming `where` if GSL fails).
double polygamma(const char* where, int order, double x);

/// Scaled complementary error function erfcx(y) = exp(y^2) erfc(y) for y >= 0, never overflowing:
/// exp(y^2) erfc(y) for y < 5, the continued fraction of erfc (Laplace) for y >= 5. Relative error ~1e-15.
double erfcx(double y);

}  // namespace elaston::stats::detail
