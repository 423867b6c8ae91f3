// Synthetic elaston data for the chart tests: energies from a Bose-Einstein law near mu -> 0- (as in real
// packings), their histogram and the stats library's fits.
#pragma once

#include <vector>

#include "elaston/stats/distributions.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"

namespace charts_test {

inline std::vector<double> boseEinsteinEnergies(std::size_t n, std::uint64_t seed = 7) {
  elaston::stats::Rng rng(seed);
  return elaston::stats::sampleBoseEinstein(elaston::stats::BoseEinsteinEnergy(5.0, -0.02), n, rng);
}

inline elaston::stats::Histogram energyHistogram(const std::vector<double>& e, std::size_t bins = 60) {
  elaston::stats::HistogramOptions o;
  o.bins = bins;
  o.lo = 0.0;
  return elaston::stats::Histogram::fromData(e, o);
}

}  // namespace charts_test
