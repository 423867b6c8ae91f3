// Curves of fitted laws, sampled for drawing (HistogramChart, the window's force chart): the laws are
// stats' (stats::FittedEnergyLaw); here they are only evaluated on the points a chart draws.
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/ml_fit.h"

namespace elaston::charts {

struct Curve {
  std::vector<double> x, y;
};

/// Where to draw a curve: [lo, hi] on linear axes; on log axes from positiveLo (> 0) to hi.
struct CurveRange {
  double lo = 0.0, hi = 0.0;
  double positiveLo = std::numeric_limits<double>::quiet_NaN();  ///< NaN: lo if > 0, else hi * 1e-4
};

/// f over the range: n points evenly spaced in x on [lo, hi] merged with n evenly spaced in ln x on
/// [positiveLo, hi], so the curve is smooth on linear and on log axes alike. Values of f that are not
/// finite are kept (the chart leaves them out). Empty unless lo < hi, both finite.
Curve sampleCurve(const std::function<double(double)>& f, CurveRange range, int n = 160);

/// y = A P(x) of a histogram fit (histogram_fit.h): its model (BE, or MB when mu is -inf or the model is
/// MB: stats::FittedEnergyLaw), its variable (energy, or force with the given kn) and its amplitude A. Empty
/// if the fit is not ok or its parameters are not usable. Throws std::invalid_argument for a force fit
/// without a kn > 0.
Curve histogramFitCurve(const stats::HistogramFit& fit, CurveRange range,
                        double kn = std::numeric_limits<double>::quiet_NaN(), int n = 160);

/// The normalised energy law of an unbinned fit (amplitude 1): BE (beta, mu; MB when mu is -inf:
/// stats::FittedEnergyLaw) and MB. Empty if the fit is not ok or gives no law.
Curve boseEinsteinCurve(const stats::BoseEinsteinMlFit& fit, CurveRange range, int n = 160);
Curve maxwellBoltzmannCurve(const stats::MaxwellBoltzmannMlFit& fit, CurveRange range, int n = 160);
/// The same laws as force laws of the linear spring with stiffness kn, P_F(F) = P_E(F^2 / (2 kn)) F / kn
/// (stats::ForceLaw). Empty as above; throws stats::InvalidInput unless kn is finite and > 0.
Curve boseEinsteinForceCurve(const stats::BoseEinsteinMlFit& fit, double kn, CurveRange range, int n = 160);
Curve maxwellBoltzmannForceCurve(const stats::MaxwellBoltzmannMlFit& fit, double kn, CurveRange range,
                                 int n = 160);

/// The range of a histogram: [first edge, last edge]; positiveLo is the first edge if > 0, else a quarter
/// of the first non-empty bin's upper edge (where its point sits on a log axis, and a little below).
CurveRange curveRange(const stats::Histogram& histogram);

}  // namespace elaston::charts
