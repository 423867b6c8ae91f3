// An experiment as JSON: read (with the line and column of a syntax error, a key given twice, and every
// key checked) and written in the same keys.
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QString>
#include <algorithm>
#include <cctype>
#include <map>

#include "pipeline/experiment.h"
#include "pipeline/experiment_keys.h"
#include "pipeline/statefile/state_file.h"

namespace elaston::pipeline {
using namespace experiment_detail;

namespace {
void walk(Experiment& e, const QJsonObject& obj, const std::string& prefix, const std::string& where) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    const std::string key = prefix + it.key().toStdString();
    const Field* f = findField(key);
    if (f) {
      setChecked(e, *f, it.value(), where);
      continue;
    }
    if (it.value().isObject()) {
      bool isGroup = false;
      for (auto& fld : registry())
        if (fld.key.rfind(key + ".", 0) == 0) isGroup = true;
      if (isGroup) {
        walk(e, it.value().toObject(), key + ".", where);
        continue;
      }
    }
    const std::string hint = closestKey(key);
    throw PipelineError(where + "unknown key '" + key + "'" +
                        (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                        "; `elaston keys` lists the keys");
  }
}

// Qt's JSON parser keeps the last of two equal keys in an object without a word; a hand-edited experiment
// with a key given twice would then run with a value its author may not have meant. `text` is valid JSON.
void refuseDuplicateKeys(const std::string& text, const std::string& where) {
  struct Level {
    bool object;
    std::string path;
    std::vector<std::string> keys;
  };
  std::vector<Level> stack;
  std::string pendingKey;  // the key whose value comes next (the name of a nested object)
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '"') {
      std::string tok;
      for (++i; i < text.size() && text[i] != '"'; ++i) {
        if (text[i] == '\\' && i + 1 < text.size()) tok += text[i++];
        tok += text[i];
      }
      std::size_t j = i + 1;
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j < text.size() && text[j] == ':' && !stack.empty() && stack.back().object) {
        Level& L = stack.back();
        const std::string full = L.path.empty() ? tok : L.path + "." + tok;
        if (std::find(L.keys.begin(), L.keys.end(), tok) != L.keys.end())
          throw PipelineError(where + "key '" + full +
                              "' is given twice; accepted: each key once (which value was meant?)");
        L.keys.push_back(tok);
        pendingKey = full;
      }
    } else if (c == '{' || c == '[') {
      const std::string path = stack.empty() ? "" : (c == '{' ? pendingKey : pendingKey + "[]");
      stack.push_back(Level{c == '{', path, {}});
    } else if (c == '}' || c == ']') {
      if (!stack.empty()) stack.pop_back();
    }
  }
}

}  // namespace

Experiment parseExperiment(const std::string& jsonText, const Experiment& base, const std::string& origin) {
  const std::string where = origin.empty() ? "" : origin + ": ";
  QJsonParseError perr;
  const QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(jsonText), &perr);
  if (perr.error != QJsonParseError::NoError) {
    // Line and column of the offset, for people editing by hand.
    int line = 1, col = 1;
    for (int i = 0; i < perr.offset && i < static_cast<int>(jsonText.size()); ++i) {
      if (jsonText[static_cast<std::size_t>(i)] == '\n')
        ++line, col = 1;
      else
        ++col;
    }
    throw PipelineError(where + "not valid JSON at line " + std::to_string(line) + ", column " +
                        std::to_string(col) + ": " + perr.errorString().toStdString());
  }
  if (!doc.isObject()) throw PipelineError(where + "the experiment must be a JSON object { ... }");
  refuseDuplicateKeys(jsonText, where);
  Experiment e = base;
  walk(e, doc.object(), "", where);
  try {
    e.validate();
  } catch (const PipelineError& err) {
    throw PipelineError(where + err.what());
  }
  return e;
}

Experiment loadExperiment(const std::string& path, const Experiment& base) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly))
    throw PipelineError("cannot read the experiment file '" + path + "': " + f.errorString().toStdString());
  return parseExperiment(f.readAll().toStdString(), base, path);
}

std::string toJson(const Experiment& e) {
  QJsonObject root;
  // Build nested objects from dotted keys, in registry order per group.
  std::map<std::string, QJsonObject> groups;
  std::vector<std::string> order;
  for (auto& f : registry()) {
    const auto dot = f.key.find('.');
    if (dot == std::string::npos) {
      root.insert(QString::fromStdString(f.key), f.get(e));
      continue;
    }
    const std::string g = f.key.substr(0, dot), leaf = f.key.substr(dot + 1);
    if (!groups.count(g)) order.push_back(g);
    groups[g].insert(QString::fromStdString(leaf), f.get(e));
  }
  for (auto& g : order) root.insert(QString::fromStdString(g), groups[g]);
  return QJsonDocument(root).toJson(QJsonDocument::Indented).toStdString();
}

}  // namespace elaston::pipeline
