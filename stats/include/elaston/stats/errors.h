#pragma once
/// \file errors.h
/// Error types of the stats library.
///
/// Policy (applies to every public function of elaston::stats):
///  - bad input (empty data, NaN, negative values, all values equal, too few points, a parameter out of
///    its range) throws InvalidInput; the message names the function, the bad value (with its index for
///    arrays) and the accepted range;
///  - a fit that does not converge is NOT an exception: the result carries `ok == false` and a message;
///  - NumericalError is reserved for an internal GSL failure that should never happen for valid input.
/// Nothing in this library aborts the process: GSL's abort-on-error handler is switched off (initGsl()).

#include <stdexcept>

namespace elaston::stats {

/// Bad input: the what() string names the offending value and the accepted range.
class InvalidInput : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// An internal numerical failure (a GSL status that is not GSL_SUCCESS for input that was valid).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace elaston::stats
