// Numbers and law names for people: the texts the statistics write (fit summaries, verdicts) and the
// figures, reports and windows that quote them use these, so a value reads the same everywhere.
#pragma once

#include <string>

#include "elaston/stats/force_law_comparison.h"
#include "elaston/stats/model.h"

namespace elaston::stats {

/// A number for figure and report text: 3 significant digits ("31.6"), plain digits in [1e3, 1e5)
/// ("1000", not "1e+03"), "nan" / "inf" / "-inf" as such.
std::string figureNumber(double x);

/// A value with its standard error as a paper gives it: the error to two significant digits and the
/// value to the same decimal place ("81.6 ± 2.1", "6660 ± 540", "(3.14 ± 0.27)e-07"); the value alone
/// (figureNumber) when the error is not a positive finite number. UTF-8.
std::string withError(double value, double error);

/// The law's name in prose ("Bose-Einstein", "Mueth-Jaeger-Nagel"); toString() is the identifier that
/// the CSV and JSON files carry ("BoseEinstein", "MuethJaegerNagel").
const char* displayName(ModelKind model);
const char* displayName(ForceLawKind law);

/// A fit's or a check's message as a reason in prose: without the leading "functionName: " that the
/// library's messages carry for programmers ("fitForceTail: 5 forces lie above ..." reads "5 forces lie
/// above ..."). Other text is returned unchanged.
std::string reasonText(const std::string& message);

}  // namespace elaston::stats
