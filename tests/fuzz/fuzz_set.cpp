// libFuzzer target: the --set parser (applySetting, `elaston run --set key=value`). The input is one
// assignment per line, applied in order over the quick preset as `elaston run --preset quick --set ...`
// does. Properties: each is accepted or throws PipelineError (nothing else, no sanitizer report); a refused
// one leaves the experiment as it was; after every accepted one the experiment is valid and reads back from
// its own toJson().
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "pipeline/experiment.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston::pipeline;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = elaston::fuzz::asText(data, size);
  Experiment e = preset("quick");
  std::size_t from = 0;
  for (int n = 0; n < 16 && from <= text.size(); ++n) {
    const std::size_t nl = text.find('\n', from);
    const std::string assignment = text.substr(from, nl == std::string::npos ? std::string::npos : nl - from);
    from = nl == std::string::npos ? text.size() + 1 : nl + 1;
    const std::string before = toJson(e);
    try {
      applySetting(e, assignment);
    } catch (const PipelineError&) {
      ELASTON_FUZZ_ASSERT(toJson(e) == before, "a refused --set changed the experiment: " + assignment);
      continue;
    }
    const std::string json = toJson(e);
    try {
      e.validate();
      ELASTON_FUZZ_ASSERT(toJson(parseExperiment(json, Experiment{}, "toJson")) == json,
                          "after --set " + assignment + " toJson does not read back:\n" + json);
    } catch (const PipelineError& err) {
      elaston::fuzz::fail("after --set " + assignment + " the experiment is refused: " + err.what());
    }
  }
  return 0;
}
