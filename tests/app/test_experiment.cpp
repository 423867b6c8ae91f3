// Experiments: presets, JSON round trip, --set, and bad input refused with the key named.
#include <gtest/gtest.h>

#include "pipeline/experiment.h"
#include "pipeline/sweep.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston;
using namespace elaston::pipeline;

namespace {
std::string errorOf(const std::string& json) {
  try {
    parseExperiment(json, preset("paper"), "exp.json");
  } catch (const PipelineError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Experiment, PaperPresetIsTheLettersSetUp) {
  const Experiment e = preset("paper");
  EXPECT_EQ(e.sample.lx, 10);
  EXPECT_EQ(e.sample.keep, 0.8);
  EXPECT_EQ(e.sample.diameter, 1.0);
  EXPECT_EQ(e.config.material.kn, 1e4);
  EXPECT_EQ(e.config.material.gn, 16);
  EXPECT_EQ(e.config.material.density, 1);
  EXPECT_EQ(e.config.material.mu, 0);
  EXPECT_EQ(e.config.integration.dtFactor, 0.1);  // chosen by the speed-against-error study
  EXPECT_EQ(e.config.relaxation.method, Relaxation::Fire);
  EXPECT_EQ(e.sweep.samples, 8);
  const auto p = e.pressures();
  ASSERT_EQ(p.size(), 8u);
  EXPECT_DOUBLE_EQ(p.front(), 1.0);
  EXPECT_DOUBLE_EQ(p.back(), 100.0);
  for (std::size_t i = 1; i < p.size(); ++i) EXPECT_NEAR(p[i] / p[i - 1], std::pow(100.0, 1.0 / 7), 1e-12);
  EXPECT_NO_THROW(e.validate());
  EXPECT_NO_THROW(preset("quick").validate());
  EXPECT_THROW(preset("papr"), PipelineError);
}

TEST(Experiment, JsonRoundTripKeepsEveryValue) {
  Experiment e = preset("quick");
  e.config.material.kn = 12345.5;
  e.config.relaxation.method = Relaxation::Local;
  e.stressRatio = {1.0, 0.5, 0.25};
  e.sweep.pressures = {3.0, 7.5};
  e.sweep.seed = 987654321;
  e.config.integration.dt = 2.5e-4;
  const Experiment back = parseExperiment(toJson(e), Experiment{}, "");
  EXPECT_EQ(toJson(back), toJson(e));
  EXPECT_TRUE(differingKeys(back, e).empty());
  EXPECT_EQ(back.config.relaxation.method, Relaxation::Local);
  EXPECT_EQ(back.stressRatio[2], 0.25);
  EXPECT_EQ(back.sweep.seed, 987654321u);
}

// Gravity with the sweep's stress-controlled walls has no static equilibrium: refused, naming the key.
TEST(Experiment, GravityWithStressControlledWallsIsRefused) {
  const std::string m = errorOf(R"({"integration": {"gravity": [0, 0, -9.81]}})");
  EXPECT_NE(m.find("integration.gravity"), std::string::npos) << m;
  EXPECT_NE(m.find("no static equilibrium"), std::string::npos) << m;
}

TEST(Experiment, EveryFieldIsOptionalOverTheBase) {
  const Experiment e = parseExperiment(R"({"material": {"kn": 2e4}})", preset("paper"), "");
  EXPECT_EQ(e.config.material.kn, 2e4);
  EXPECT_EQ(e.config.material.gn, 16);
  EXPECT_EQ(e.sample.keep, 0.8);
  EXPECT_EQ(differingKeys(e, preset("paper")), std::vector<std::string>{"material.kn"});
}

TEST(Experiment, UnknownKeyIsRefusedWithItsNameAndASuggestion) {
  const std::string m = errorOf(R"({"material": {"kN": 2e4}})");
  EXPECT_NE(m.find("exp.json"), std::string::npos) << m;
  EXPECT_NE(m.find("unknown key 'material.kN'"), std::string::npos) << m;
  EXPECT_NE(m.find("material.kn"), std::string::npos) << m;
  EXPECT_NE(errorOf(R"({"bogus": 1})").find("'bogus'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"sample": {"keep": 0.5, "colour": "red"}})").find("'sample.colour'"),
            std::string::npos);
}

TEST(Experiment, WrongTypeIsRefusedWithTheKey) {
  std::string m = errorOf(R"({"sample": {"keep": "0.8"}})");
  EXPECT_NE(m.find("'sample.keep'"), std::string::npos) << m;
  EXPECT_NE(m.find("expected number"), std::string::npos) << m;
  m = errorOf(R"({"sweep": {"samples": 2.5}})");
  EXPECT_NE(m.find("'sweep.samples'"), std::string::npos) << m;
  m = errorOf(R"({"walls": {"stressRatio": [1, 1]}})");
  EXPECT_NE(m.find("'walls.stressRatio'"), std::string::npos) << m;
  EXPECT_NE(m.find("got an array of 2 elements"), std::string::npos) << m;
  m = errorOf(R"({"relaxation": {"method": "newton"}})");
  EXPECT_NE(m.find("'relaxation.method'"), std::string::npos) << m;
  EXPECT_NE(m.find("\"fire\""), std::string::npos) << m;
  m = errorOf(R"({"outputs": {"figures": 1}})");
  EXPECT_NE(m.find("'outputs.figures'"), std::string::npos) << m;
}

TEST(Experiment, OutOfRangeValueIsRefusedWithKeyValueAndRange) {
  std::string m = errorOf(R"({"sample": {"keep": 1.5}})");
  EXPECT_NE(m.find("sample.keep"), std::string::npos) << m;
  EXPECT_NE(m.find("1.5"), std::string::npos) << m;
  EXPECT_NE(m.find("(0, 1]"), std::string::npos) << m;
  m = errorOf(R"({"material": {"kn": -1}})");
  EXPECT_NE(m.find("material.kn"), std::string::npos) << m;
  m = errorOf(R"({"sweep": {"pressures": [1, -2]}})");
  EXPECT_NE(m.find("sweep.pressures[1]"), std::string::npos) << m;
  m = errorOf(R"({"sweep": {"samples": 0}})");
  EXPECT_NE(m.find("sweep.samples"), std::string::npos) << m;
  m = errorOf(R"({"integration": {"dtFactor": 0.9}})");
  EXPECT_NE(m.find("integration.dtFactor"), std::string::npos) << m;
}

TEST(Experiment, SyntaxErrorNamesTheLine) {
  const std::string m = errorOf("{\n \"material\": {\n  \"kn\": 1e4,,\n }\n}");
  EXPECT_NE(m.find("line 3"), std::string::npos) << m;
  EXPECT_NE(errorOf("[1, 2]").find("JSON object"), std::string::npos);
}

TEST(Experiment, SetAssignments) {
  Experiment e = preset("paper");
  applySetting(e, "material.kn=2e4");
  applySetting(e, "relaxation.method=dashpot");  // a bare word is a string
  applySetting(e, "sweep.pressures=[5, 50]");
  applySetting(e, "outputs.figures=false");
  EXPECT_EQ(e.config.material.kn, 2e4);
  EXPECT_EQ(e.config.relaxation.method, Relaxation::Dashpot);
  EXPECT_EQ(e.pressures(), (std::vector<double>{5, 50}));
  EXPECT_FALSE(e.outputs.figures);
  const Experiment before = e;
  EXPECT_THROW(applySetting(e, "material.kn=-3"), PipelineError);
  EXPECT_THROW(applySetting(e, "material.kn"), PipelineError);
  EXPECT_THROW(applySetting(e, "materal.kn=3"), PipelineError);
  EXPECT_EQ(toJson(e), toJson(before)) << "a refused --set changes nothing";
}

TEST(Experiment, KeyDocsCoverTheDefaults) {
  const auto keys = experimentKeys();
  EXPECT_GT(keys.size(), 50u);
  for (auto& k : keys) {
    EXPECT_FALSE(k.doc.empty()) << k.key;
    EXPECT_FALSE(k.range.empty()) << k.key;
  }
}

TEST(Experiment, AKeyGivenTwiceIsRefused) {
  // Qt's parser would keep the last value without a word.
  std::string m = errorOf(R"({"material": {"kn": 1e4, "kn": 2e4}})");
  EXPECT_NE(m.find("'material.kn' is given twice"), std::string::npos) << m;
  EXPECT_NE(m.find("exp.json"), std::string::npos) << m;
  m = errorOf(R"({"material": {"kn": 1e4}, "material": {"density": 2}})");
  EXPECT_NE(m.find("'material' is given twice"), std::string::npos) << m;
  // The same leaf name in different groups, strings holding quotes and colons, arrays: no duplicate.
  m = errorOf(R"({"name": "a \"kn\": b", "sample": {"lx": 6}, "walls": {"stressRatio": [1, 1, 2]},
                  "sweep": {"pressures": [1, 2]}, "material": {"kn": 1e4}})");
  EXPECT_EQ(m, "");
}

TEST(Experiment, TargetCountBeyondTheLatticeIsRefusedBeforeAnythingRuns) {
  int nx = 0, ny = 0, nz = 0;
  Experiment e = preset("quick");
  hcpDimensions(e.sample, nx, ny, nz);
  const int sites = nx * ny * nz;
  e.sample.targetCount = sites;
  EXPECT_NO_THROW(e.validate());
  e.sample.targetCount = sites + 1;
  try {
    e.validate();
    FAIL() << "targetCount beyond the sites was accepted";
  } catch (const PipelineError& ex) {
    const std::string m = ex.what();
    EXPECT_NE(m.find("sample.targetCount"), std::string::npos) << m;
    EXPECT_NE(m.find("[0, " + std::to_string(sites) + "]"), std::string::npos) << m;
  }
}

TEST(Experiment, KeyDefaultsAreWhatARunWithoutAPresetGets) {
  const Experiment paper = preset("paper");
  for (auto& k : experimentKeys()) {
    if (k.key == "sample.keep") {
      EXPECT_EQ(k.defaultValue, "0.8");
      EXPECT_EQ(k.otherPresets, "");
    }
    if (k.key == "integration.dtFactor") {
      EXPECT_EQ(k.defaultValue, "0.1");
    }
    if (k.key == "integration.exactEnergyBooks") {
      EXPECT_EQ(k.defaultValue, "false");
    }
    if (k.key == "sample.lx") {
      EXPECT_EQ(k.defaultValue, "10");
      EXPECT_EQ(k.otherPresets, "quick: 6");
    }
  }
  EXPECT_EQ(paper.sample.keep, 0.8);
}
