// The presets come from resources/presets/*.json, compiled in through resources/presets.qrc. Each must give
// the experiment the code-built presets gave before the move: golden/<name>.json is what that code wrote as
// experiment.json (toJson of the preset), captured before the move. Keys added since keep their defaults.
#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <map>
#include <set>
#include <string>

#include "pipeline/experiment.h"
#include "pipeline/statefile/state_file.h"

using namespace elaston;
using namespace elaston::pipeline;

namespace {

QJsonObject readGolden(const std::string& name) {
  QFile f(QString::fromStdString(std::string(ELASTON_PRESET_GOLDEN_DIR) + "/" + name + ".json"));
  EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << name;
  return QJsonDocument::fromJson(f.readAll()).object();
}

QJsonObject asObject(const Experiment& e) {
  return QJsonDocument::fromJson(QByteArray::fromStdString(toJson(e))).object();
}

/// Every leaf key of `o` ("material.kn") with its value.
void leaves(const QJsonObject& o, const std::string& prefix, std::map<std::string, QJsonValue>& out) {
  for (auto it = o.begin(); it != o.end(); ++it) {
    const std::string key = prefix + it.key().toStdString();
    if (it.value().isObject())
      leaves(it.value().toObject(), key + ".", out);
    else
      out[key] = it.value();
  }
}

std::map<std::string, QJsonValue> leaves(const QJsonObject& o) {
  std::map<std::string, QJsonValue> out;
  leaves(o, "", out);
  return out;
}

std::string text(const QJsonValue& v) {
  QJsonObject o;
  o.insert("v", v);
  return QJsonDocument(o).toJson(QJsonDocument::Compact).toStdString();
}

}  // namespace

TEST(Presets, TheSameNamesAsBeforeTheMove) {
  const auto names = presetNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), (std::set<std::string>{"paper", "quick"}));
}

TEST(Presets, EachEqualsWhatTheCodeBuiltPresetGave) {
  const auto defaults = leaves(asObject(Experiment{}));
  for (const std::string name : {"paper", "quick"}) {
    SCOPED_TRACE(name);
    const auto golden = leaves(readGolden(name));
    ASSERT_GT(golden.size(), 50u);  // the whole experiment, not a fragment
    const auto now = leaves(asObject(preset(name)));
    for (const auto& [key, value] : golden) {
      ASSERT_TRUE(now.count(key)) << key << " is gone";
      EXPECT_EQ(text(now.at(key)), text(value)) << key;
    }
    // A key the experiment gained after the capture: the preset leaves it at the built-in default.
    for (const auto& [key, value] : now)
      if (!golden.count(key)) {
        ASSERT_TRUE(defaults.count(key)) << key;
        EXPECT_EQ(text(value), text(defaults.at(key))) << key << " (not in the capture)";
      }
  }
}

TEST(Presets, FromTheCompiledInFilesNotFromCode) {
  // The files are in the resource system under :/presets, one per preset, and read over the defaults.
  for (const std::string name : {"paper", "quick"}) {
    QFile f(QString::fromStdString(":/presets/" + name + ".json"));
    ASSERT_TRUE(f.open(QIODevice::ReadOnly)) << name;
    const Experiment fromFile = parseExperiment(f.readAll().toStdString(), Experiment{}, name);
    EXPECT_EQ(toJson(fromFile), toJson(preset(name))) << name;
    EXPECT_EQ(fromFile.name, name);
  }
}

TEST(Presets, AnUnknownNameIsRefusedWithTheAcceptedOnes) {
  try {
    preset("paperr");
    FAIL() << "no error";
  } catch (const PipelineError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown preset 'paperr': accepted paper, quick"), std::string::npos)
        << e.what();
  }
}

TEST(Presets, EveryFileOfResourcesPresetsIsCompiledInAsItIs) {
  // A file added to resources/presets/ but not to presets.qrc would never be a preset, and one left in
  // the .qrc after its file went would be a preset nobody can edit: the names match the folder's files,
  // and each compiled-in copy is its file byte for byte.
  const QDir dir(QStringLiteral(ELASTON_PRESETS_SOURCE_DIR));
  ASSERT_TRUE(dir.exists()) << ELASTON_PRESETS_SOURCE_DIR;
  std::set<std::string> files;
  for (const QString& file : dir.entryList({QStringLiteral("*.json")}, QDir::Files)) {
    const std::string name = QFileInfo(file).completeBaseName().toStdString();
    files.insert(name);
    QFile source(dir.filePath(file)), compiled(QString::fromStdString(":/presets/" + name + ".json"));
    ASSERT_TRUE(source.open(QIODevice::ReadOnly)) << name;
    ASSERT_TRUE(compiled.open(QIODevice::ReadOnly)) << name << " is not in resources/presets.qrc";
    EXPECT_EQ(compiled.readAll(), source.readAll()) << name;
  }
  const auto names = presetNames();
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()), files);
}
