#include "elaston/stats/model.h"

namespace elaston::stats {

const char* toString(ModelKind model) {
  switch (model) {
    case ModelKind::BoseEinstein:
      return "BoseEinstein";
    case ModelKind::MaxwellBoltzmann:
      return "MaxwellBoltzmann";
    case ModelKind::Gamma:
      return "Gamma";
  }
  return "?";
}

int parameterCount(ModelKind model) {
  return model == ModelKind::MaxwellBoltzmann ? 1 : 2;
}

double aicc(double logLikelihood, int parameters, std::size_t n) {
  const double k = parameters;
  const double nn = static_cast<double>(n);
  if (nn <= k + 1.0) return std::numeric_limits<double>::quiet_NaN();
  return -2.0 * logLikelihood + 2.0 * k + 2.0 * k * (k + 1.0) / (nn - k - 1.0);
}

double bic(double logLikelihood, int parameters, std::size_t n) {
  return -2.0 * logLikelihood + parameters * std::log(static_cast<double>(n));
}

void completeQuality(FitQuality& q) {
  q.aicc = aicc(q.logLikelihood, q.parameters, q.n);
  q.bic = bic(q.logLikelihood, q.parameters, q.n);
}

}  // namespace elaston::stats
