// The experiment's keys: one entry per leaf key ("material.kn", ...) with its type, accepted range and
// meaning, and typed access to the Experiment; a JSON value is checked against its key before it is set.
// Private to the experiment's files (experiment_keys.cpp, experiment_json.cpp).
#pragma once

#include <QJsonValue>
#include <functional>
#include <string>
#include <vector>

#include "pipeline/experiment.h"

namespace elaston::pipeline::experiment_detail {

enum class Kind { Number, Integer, Boolean, String, Vector3, NumberList };

struct Field {
  std::string key;
  Kind kind;
  std::string range;  ///< accepted values, for the docs and the messages
  std::string doc;
  std::function<QJsonValue(const Experiment&)> get;
  std::function<void(Experiment&, const QJsonValue&)> set;  ///< value already type-checked
  std::vector<std::string> choices = {};                    ///< for String
};

/// Every key, in the order toJson writes them.
const std::vector<Field>& registry();
/// The field of a dotted key, or nullptr.
const Field* findField(const std::string& key);
/// The key nearest to a mistyped one (edit distance under 4), or "".
std::string closestKey(const std::string& key);
/// Sets `v` after checking its JSON type and, for integers, its range; `where` prefixes the message.
void setChecked(Experiment& e, const Field& f, const QJsonValue& v, const std::string& where);
/// The name of a wall mode as the key walls.mode spells it ("stress", "fixed", "none").
std::string wallModeName(WallMode m);

}  // namespace elaston::pipeline::experiment_detail
