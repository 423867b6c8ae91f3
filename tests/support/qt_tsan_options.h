// ThreadSanitizer options for test programs that run Qt (and Mesa) code: Debian's Qt and Mesa are not
// instrumented, so their own synchronisation is invisible to TSan and it reports their internal
// hand-overs (posted events, QThreadPool tasks of the raster painter, llvmpipe's threads) as races.
// ignore_noninstrumented_modules drops the interceptor calls made *from* those libraries; every access
// made by our (instrumented) code is still checked. The suppression file (tests/gui/tsan.supp, which
// explains each entry) names no function of ours. Included once, by the test program's main file.
// TSAN_OPTIONS from the environment (the tsan preset's halt_on_error=1, ...) still applies on top.
#pragma once

#if defined(__SANITIZE_THREAD__) && defined(ELASTON_TSAN_SUPPRESSIONS)
extern "C" const char* __tsan_default_options() {
  return "ignore_noninstrumented_modules=1:suppressions=" ELASTON_TSAN_SUPPRESSIONS;
}
#endif
