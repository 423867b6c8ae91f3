#pragma once
/// \file gsl_init.h
/// One-time GSL set-up.

namespace elaston::stats {

/// Switches GSL's default error handler (which aborts the process) off, once per process.
///
/// Idempotent and thread-safe; every entry point of this library that calls GSL calls it first, so users
/// never need to, but an application may call it at start-up. Note that the GSL handler is global: after
/// this call, other GSL users in the same process also get status codes instead of an abort.
void initGsl();

}  // namespace elaston::stats
