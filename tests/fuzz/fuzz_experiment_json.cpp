// libFuzzer target: the experiment JSON reader (parseExperiment, what `elaston run FILE` and the window's
// File > Open read). Properties: it accepts or throws PipelineError (nothing else, no sanitizer report),
// and an accepted experiment is valid and reads back from its own toJson() to the same experiment.
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "pipeline/experiment.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston::pipeline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const Experiment base = preset("quick");
  Experiment e;
  try {
    e = parseExperiment(elaston::fuzz::asText(data, size), base, "experiment.json");
  } catch (const PipelineError&) {
    return 0;
  }
  const std::string json = toJson(e);
  try {
    e.validate();
    ELASTON_FUZZ_ASSERT(toJson(parseExperiment(json, Experiment{}, "toJson")) == json,
                        "toJson does not read back to the same experiment:\n" + json);
  } catch (const PipelineError& err) {
    elaston::fuzz::fail(std::string("an accepted experiment is refused on its own toJson: ") + err.what());
  }
  (void)e.pressures();
  return 0;
}
