#include "elaston/stats/gsl_init.h"

#include <gsl/gsl_errno.h>

namespace elaston::stats {

void initGsl() {
  // A function-local static is initialised exactly once, thread-safely (C++11 "magic statics").
  static const bool done = [] {
    gsl_set_error_handler_off();
    return true;
  }();
  (void)done;
}

}  // namespace elaston::stats
