#pragma once
/// \file stats.h
/// Umbrella header of the elaston statistics library (README.md in stats/ gives the tour).

#include "elaston/stats/distributions.h"
#include "elaston/stats/ensemble.h"
#include "elaston/stats/errors.h"
#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/force_law_fit.h"
#include "elaston/stats/force_law_sampling.h"
#include "elaston/stats/force_laws.h"
#include "elaston/stats/format.h"
#include "elaston/stats/gsl_init.h"
#include "elaston/stats/histogram.h"
#include "elaston/stats/histogram_fit.h"
#include "elaston/stats/ml_fit.h"
#include "elaston/stats/model.h"
#include "elaston/stats/model_comparison.h"
#include "elaston/stats/polylog.h"
#include "elaston/stats/regression.h"
#include "elaston/stats/rng.h"
#include "elaston/stats/sampling.h"
#include "elaston/stats/tail_fit.h"
