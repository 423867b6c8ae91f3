#include "charts/fit_curves.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "elaston/stats/fitted_law.h"

namespace elaston::charts {

Curve sampleCurve(const std::function<double(double)>& f, CurveRange range, int n) {
  Curve c;
  const double lo = range.lo, hi = range.hi;
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi) || n < 2) return c;
  std::vector<double> xs;
  xs.reserve(static_cast<std::size_t>(2 * n));
  for (int i = 0; i < n; ++i) xs.push_back(lo + (hi - lo) * i / (n - 1));
  if (hi > 0.0) {
    double l = range.positiveLo > 0.0 && range.positiveLo < hi ? range.positiveLo : lo;
    if (!(l > 0.0)) l = hi * 1e-4;
    for (int i = 0; i < n; ++i)
      xs.push_back(std::exp(std::log(l) + (std::log(hi) - std::log(l)) * i / (n - 1)));
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  c.x = xs;
  c.y.reserve(xs.size());
  for (double x : xs) c.y.push_back(f(x));
  return c;
}

namespace {

template <class Law>
std::function<double(double)> pdfOf(const Law& law, double amplitude) {
  return [law, amplitude](double x) { return amplitude * law.pdf(x); };
}

std::optional<stats::FittedEnergyLaw> lawOf(const stats::BoseEinsteinMlFit& fit) {
  return fit.ok ? stats::FittedEnergyLaw::boseEinstein(fit.beta, fit.mu) : std::nullopt;
}

std::optional<stats::FittedEnergyLaw> lawOf(const stats::MaxwellBoltzmannMlFit& fit) {
  return fit.ok ? stats::FittedEnergyLaw::maxwellBoltzmann(fit.beta) : std::nullopt;
}

}  // namespace

Curve histogramFitCurve(const stats::HistogramFit& fit, CurveRange range, double kn, int n) {
  const bool force = fit.variable == stats::FitVariable::Force;
  if (force && !(kn > 0.0 && std::isfinite(kn))) {
    throw std::invalid_argument("histogramFitCurve: a force fit needs kn > 0 to draw its law");
  }
  if (!fit.ok || fit.model == stats::ModelKind::Gamma) return {};
  const auto law = fit.model == stats::ModelKind::BoseEinstein
                       ? stats::FittedEnergyLaw::boseEinstein(fit.beta, fit.mu)
                       : stats::FittedEnergyLaw::maxwellBoltzmann(fit.beta);
  if (!law) return {};
  const double a = std::isfinite(fit.amplitude) ? fit.amplitude : 1.0;
  if (force) {
    const auto pdf = law->forcePdf(kn);
    return sampleCurve([&pdf, a](double x) { return a * pdf(x); }, range, n);
  }
  return sampleCurve(pdfOf(*law, a), range, n);
}

Curve boseEinsteinCurve(const stats::BoseEinsteinMlFit& fit, CurveRange range, int n) {
  const auto law = lawOf(fit);
  return law ? sampleCurve(pdfOf(*law, 1.0), range, n) : Curve{};
}

Curve maxwellBoltzmannCurve(const stats::MaxwellBoltzmannMlFit& fit, CurveRange range, int n) {
  const auto law = lawOf(fit);
  return law ? sampleCurve(pdfOf(*law, 1.0), range, n) : Curve{};
}

Curve boseEinsteinForceCurve(const stats::BoseEinsteinMlFit& fit, double kn, CurveRange range, int n) {
  const auto law = lawOf(fit);
  return law ? sampleCurve(law->forcePdf(kn), range, n) : Curve{};
}

Curve maxwellBoltzmannForceCurve(const stats::MaxwellBoltzmannMlFit& fit, double kn, CurveRange range,
                                 int n) {
  const auto law = lawOf(fit);
  return law ? sampleCurve(law->forcePdf(kn), range, n) : Curve{};
}

CurveRange curveRange(const stats::Histogram& histogram) {
  CurveRange r;
  const auto& edges = histogram.edges();
  if (edges.size() < 2) return r;
  r.lo = edges.front();
  r.hi = edges.back();
  if (r.lo > 0.0) {
    r.positiveLo = r.lo;
    return r;
  }
  const auto& counts = histogram.counts();
  for (std::size_t i = 0; i < counts.size(); ++i) {
    if (counts[i] > 0 && edges[i + 1] > 0.0) {
      r.positiveLo = 0.25 * edges[i + 1];
      break;
    }
  }
  return r;
}

}  // namespace elaston::charts
