#pragma once
/// \file polylog.h
/// The polylogarithm Li_s(z) = sum_{k>=1} z^k / k^s for real s and 0 <= z <= 1 (GSL has none).
///
/// The Bose-Einstein law needs Li_{3/2} (normalisation), Li_{5/2} (mean), Li_2 (mean force) and, for the
/// likelihood derivatives, Li_{1/2} and Li_{-1/2}, all at z = exp(beta mu) in (0, 1].
///
/// Method:
///  - z <= 1/2 (x = -ln z >= ln 2): the defining series, summed until the terms drop below 1e-17 of the sum;
///  - z > 1/2: the expansion around x = -ln z = 0 (convergent for |x| < 2 pi),
///      Li_s(e^-x) = Gamma(1 - s) x^(s-1) + sum_{k>=0} zeta(s - k) (-x)^k / k!         (s not a positive
///      integer)
///    and for s = n a positive integer the k = n-1 term is replaced by (-x)^(n-1)/(n-1)! (H_{n-1} - ln x);
///  - z = 1: zeta(s), defined for s > 1 only.
/// Accuracy: better than 2e-14 relative for half-integer and integer s over the whole range (tested against
/// mpmath at 50 digits in tests/stats/test_polylog.cpp); the worst case is just above z = 1/2, where the
/// expansion's terms cancel by a factor ~5 and carry gsl_sf_zeta's ~2e-15 error. Non-integer s within ~1e-3
/// of an integer lose digits in the expansion (the Gamma and zeta poles cancel) and are not covered by the
/// tests.
///
/// Prefer the x-forms near z = 1: z = exp(beta mu) rounds to 1 for |beta mu| < 1e-16 while x = -beta mu
/// keeps every digit, so there is no cancellation as mu -> 0-.

namespace elaston::stats {

/// Li_s(z) for 0 <= z <= 1; z = 1 requires s > 1. Throws InvalidInput otherwise (message names s, z).
double polylog(double s, double z);

/// Li_s(exp(-x)) for x >= 0 (x = +inf gives 0); x = 0 requires s > 1. Throws InvalidInput otherwise.
double polylogNegExp(double s, double x);

/// ln Li_s(exp(-x)) for x >= 0; for large x it is computed as -x + ln(sum_k e^{-(k-1)x} k^{-s}), so it
/// never underflows (x = +inf gives -inf). Same domain as polylogNegExp.
double logPolylogNegExp(double s, double x);

/// Li_s(e^-x) / e^-x = sum_{k>=1} e^{-(k-1)x} k^{-s}, finite and -> 1 as x -> inf. Same domain.
double polylogNegExpScaled(double s, double x);

}  // namespace elaston::stats
