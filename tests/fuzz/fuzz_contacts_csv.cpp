// libFuzzer target: the contacts CSV reader of `elaston analyze` (readContacts: the CSV parser, the columns
// force, energy, overlap, id1, id2, tangential_force and their checks), then the statistics on what it
// accepted, as `elaston analyze CONTACTS.csv --bootstrap 0` runs them (no --kn: forces dropped, Kn = 1).
// --kn 1e4 is given when the input's size is even and --include-walls when size % 4 >= 2, so every
// combination is reached. Properties: readContacts accepts or throws PipelineError (nothing else, no
// sanitizer report); what it accepts has at least one energy, every energy and force finite and >= 0, and
// either no force or one per energy; the statistics on it throw nothing but PipelineError either.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "pipeline/analysis.h"
#include "pipeline/contacts.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston::pipeline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ContactsOptions o;
  if (size % 2 == 0) o.kn = 1e4;
  o.includeWalls = size % 4 >= 2;
  Contacts c;
  try {
    c = readContacts(elaston::fuzz::asText(data, size), "CONTACTS.csv", o);
  } catch (const PipelineError&) {
    return 0;
  }
  ELASTON_FUZZ_ASSERT(!c.energies.empty(), "accepted with no contacts");
  ELASTON_FUZZ_ASSERT(c.forces.empty() || c.forces.size() == c.energies.size(),
                      "forces and energies of different counts");
  for (double x : c.energies)
    ELASTON_FUZZ_ASSERT(std::isfinite(x) && x >= 0, "an energy that is negative or not finite");
  for (double x : c.forces)
    ELASTON_FUZZ_ASSERT(std::isfinite(x) && x >= 0, "a force that is negative or not finite");
  double kn = o.kn;
  if (!std::isfinite(kn)) c.forces.clear(), kn = 1.0;
  try {
    (void)analyseContacts(std::move(c.energies), std::move(c.forces), kn, 0, 1);
  } catch (const PipelineError&) {
  }
  return 0;
}
