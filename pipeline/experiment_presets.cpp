// The presets: the experiment files of resources/presets/, compiled in.
#include <QDir>
#include <QFileInfo>
#include <QString>
#include <map>

#include "pipeline/experiment.h"
#include "pipeline/statefile/state_file.h"

// Q_INIT_RESOURCE names the function rcc generates for resources/presets.qrc; it must be called from the
// global namespace. Calling it also keeps the linker from dropping the resources from this static library.
static void initPresetResources() {
  Q_INIT_RESOURCE(presets);
}

namespace elaston::pipeline {
namespace {

// The presets are the experiment files of resources/presets/, compiled into this library through
// resources/presets.qrc; each is read over the built-in defaults. Read once (`elaston keys` asks for every
// preset once per key); a file that does not parse is refused with its name and the key.
const std::map<std::string, Experiment>& presets() {
  static const std::map<std::string, Experiment> all = [] {
    initPresetResources();
    std::map<std::string, Experiment> m;
    const QDir dir(QStringLiteral(":/presets"));
    for (const QString& file : dir.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name))
      m.emplace(QFileInfo(file).completeBaseName().toStdString(),
                loadExperiment(dir.filePath(file).toStdString(), Experiment{}));
    if (m.empty()) throw PipelineError("no presets compiled in (resources/presets.qrc is empty)");
    return m;
  }();
  return all;
}

}  // namespace

Experiment preset(const std::string& name) {
  const auto& all = presets();
  if (const auto it = all.find(name); it != all.end()) return it->second;
  std::string list;
  for (auto& n : presetNames()) list += (list.empty() ? "" : ", ") + n;
  throw PipelineError("unknown preset '" + name + "': accepted " + list);
}

std::vector<std::string> presetNames() {
  std::vector<std::string> names;
  for (auto& [n, e] : presets()) names.push_back(n);
  return names;
}

}  // namespace elaston::pipeline
