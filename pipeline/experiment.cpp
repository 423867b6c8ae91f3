#include "pipeline/experiment.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QString>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <sstream>

#include "elaston/types.h"
#include "pipeline/statefile/state_file.h"
#include "elaston/text/numbers.h"

// Q_INIT_RESOURCE names the function rcc generates for resources/presets.qrc; it must be called from the
// global namespace. Calling it also keeps the linker from dropping the resources from this static library.
static void initPresetResources() {
  Q_INIT_RESOURCE(presets);
}

namespace elaston::pipeline {
namespace {

// ---- The key registry: one entry per leaf key, with typed access to the Experiment. -------------------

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

const char* kindName(Kind k) {
  switch (k) {
    case Kind::Number:
      return "number";
    case Kind::Integer:
      return "integer";
    case Kind::Boolean:
      return "boolean";
    case Kind::String:
      return "string";
    case Kind::Vector3:
      return "array of 3 numbers";
    case Kind::NumberList:
      return "array of numbers";
  }
  return "?";
}

std::string jsonTypeName(const QJsonValue& v) {
  switch (v.type()) {
    case QJsonValue::Null:
      return "null";
    case QJsonValue::Bool:
      return "boolean";
    case QJsonValue::Double:
      return "number";
    case QJsonValue::String:
      return "string \"" + v.toString().toStdString() + "\"";
    case QJsonValue::Array: {
      const auto n = v.toArray().size();
      return "an array of " + std::to_string(n) + (n == 1 ? " element" : " elements");
    }
    case QJsonValue::Object:
      return "object";
    default:
      return "undefined";
  }
}

#define EL_NUM(KEY, MEMBER, RANGE, DOC)                                                      \
  Field {                                                                                    \
    KEY, Kind::Number, RANGE, DOC, [](const Experiment& e) { return QJsonValue(e.MEMBER); }, \
        [](Experiment& e, const QJsonValue& v) { e.MEMBER = v.toDouble(); }                  \
  }
#define EL_INT(KEY, MEMBER, RANGE, DOC)                                                                      \
  Field {                                                                                                    \
    KEY, Kind::Integer, RANGE, DOC,                                                                          \
        [](const Experiment& e) { return QJsonValue(static_cast<double>(e.MEMBER)); },                       \
        [](Experiment& e, const QJsonValue& v) {                                                             \
          using T = decltype(e.MEMBER);                                                                      \
          const double x = v.toDouble(); /* an integer within 2^53 (setChecked); the member may be narrower */ \
          if (x > static_cast<double>(std::numeric_limits<T>::max()) ||                                      \
              x < static_cast<double>(std::numeric_limits<T>::lowest()))                                     \
            throw PipelineError(text::format("key '%s' = %s is out of range: accepted %s", KEY,              \
                                             text::shortest(x), RANGE));                                     \
          e.MEMBER = static_cast<T>(x);                                                                      \
        }                                                                                                    \
  }
#define EL_BOOL(KEY, MEMBER, DOC)                                                                       \
  Field {                                                                                               \
    KEY, Kind::Boolean, "true or false", DOC, [](const Experiment& e) { return QJsonValue(e.MEMBER); }, \
        [](Experiment& e, const QJsonValue& v) { e.MEMBER = v.toBool(); }                               \
  }

template <class E>
struct EnumNames {
  std::vector<std::pair<E, std::string>> names;
  std::string of(E e) const {
    for (auto& [k, n] : names)
      if (k == e) return n;
    return "?";
  }
  std::vector<std::string> list() const {
    std::vector<std::string> r;
    for (auto& kv : names) r.push_back(kv.second);
    return r;
  }
};

const EnumNames<Relaxation> kRelaxation{{{Relaxation::Fire, "fire"},
                                         {Relaxation::Dashpot, "dashpot"},
                                         {Relaxation::Viscous, "viscous"},
                                         {Relaxation::Local, "local"},
                                         {Relaxation::Fire2, "fire2"}}};
const EnumNames<WallMode> kWallMode{
    {{WallMode::StressControlled, "stress"}, {WallMode::Fixed, "fixed"}, {WallMode::None, "none"}}};
const EnumNames<Polydispersity> kPoly{{{Polydispersity::None, "none"},
                                       {Polydispersity::Uniform, "uniform"},
                                       {Polydispersity::Lognormal, "lognormal"}}};

template <class E>
Field enumField(std::string key, std::string doc, const EnumNames<E>& names,
                std::function<E&(Experiment&)> ref) {
  std::string range;
  for (auto& n : names.list()) range += (range.empty() ? "" : ", ") + std::string("\"") + n + "\"";
  Field f{key,
          Kind::String,
          "one of " + range,
          doc,
          [ref, &names](const Experiment& e) {
            return QJsonValue(QString::fromStdString(names.of(ref(const_cast<Experiment&>(e)))));
          },
          [ref, &names, key, range](Experiment& e, const QJsonValue& v) {
            const std::string s = v.toString().toStdString();
            for (auto& [k, n] : names.names)
              if (n == s) {
                ref(e) = k;
                return;
              }
            throw PipelineError("key '" + key + "' = \"" + s + "\" is not accepted: one of " + range);
          },
          names.list()};
  return f;
}

Field vec3(std::string key, std::string range, std::string doc,
           std::function<std::array<double, 3>&(Experiment&)> ref) {
  return Field{key,
               Kind::Vector3,
               range,
               doc,
               [ref](const Experiment& e) {
                 auto& a = ref(const_cast<Experiment&>(e));
                 return QJsonValue(QJsonArray{a[0], a[1], a[2]});
               },
               [ref](Experiment& e, const QJsonValue& v) {
                 auto arr = v.toArray();
                 auto& a = ref(e);
                 for (int i = 0; i < 3; ++i) a[static_cast<std::size_t>(i)] = arr[i].toDouble();
               }};
}

const std::vector<Field>& registry() {
  static const std::vector<Field> fields = [] {
    std::vector<Field> f;
    f.push_back(Field{"name", Kind::String, "any text", "a label for the study, copied into every output",
                      [](const Experiment& e) { return QJsonValue(QString::fromStdString(e.name)); },
                      [](Experiment& e, const QJsonValue& v) { e.name = v.toString().toStdString(); }});
    // sample
    f.push_back(
        EL_NUM("sample.lx", sample.lx, "[1, 1e4]", "box edge x in sphere diameters (floor(lx) sites)"));
    f.push_back(EL_NUM("sample.ly", sample.ly, "[1, 1e4]", "box edge y in diameters"));
    f.push_back(EL_NUM("sample.lz", sample.lz, "[1, 1e4]", "box edge z in diameters"));
    f.push_back(EL_NUM("sample.diameter", sample.diameter, "(0, inf)", "sphere diameter d"));
    f.push_back(EL_NUM("sample.keep", sample.keep, "(0, 1]", "probability that a lattice site is kept"));
    f.push_back(EL_INT("sample.targetCount", sample.targetCount, "[0, sites]",
                       "if >= 1: keep exactly this many sites instead (keep is then ignored)"));
    f.push_back(enumField<Polydispersity>("sample.poly", "radius spread", kPoly,
                                          [](Experiment& e) -> Polydispersity& { return e.sample.poly; }));
    f.push_back(EL_NUM("sample.polyWidth", sample.polyWidth, "[0, 1)", "width of the radius spread"));
    f.push_back(
        EL_NUM("sample.jitter", sample.jitter, "[0, 0.1]", "random displacement of each site, in diameters"));
    // material
    f.push_back(EL_NUM("material.kn", config.material.kn, "(0, inf)", "normal stiffness Kn"));
    f.push_back(EL_NUM("material.gn", config.material.gn, "[0, inf)", "normal dashpot (force per velocity)"));
    f.push_back(EL_NUM("material.restitution", config.material.restitution, "[0, 1]",
                       "if > 0: gn derived from this restitution coefficient"));
    f.push_back(EL_NUM("material.density", config.material.density, "(0, inf)", "sphere density"));
    f.push_back(EL_NUM("material.mu", config.material.mu, "[0, inf)", "Coulomb friction; 0 = frictionless"));
    f.push_back(EL_NUM("material.ktOverKn", config.material.ktOverKn, "(0, inf)", "Kt / Kn (friction only)"));
    f.push_back(EL_NUM("material.gtOverGn", config.material.gtOverGn, "[0, inf)", "Gt / Gn (friction only)"));
    f.push_back(
        EL_NUM("material.wallKn", config.material.wallKn, "[0, inf)", "sphere-wall stiffness; 0 = kn"));
    // walls
    f.push_back(enumField<WallMode>("walls.mode", "wall control", kWallMode,
                                    [](Experiment& e) -> WallMode& { return e.config.walls.mode; }));
    f.push_back(vec3("walls.stressRatio", "each >= 0, at least one > 0",
                     "principal stresses = pressure * stressRatio ([1,1,1]: hydrostatic)",
                     [](Experiment& e) -> std::array<double, 3>& { return e.stressRatio; }));
    f.push_back(EL_NUM("walls.rampTime", config.walls.rampTime, "[0, inf)",
                       "time over which the stress ramps from 0 to the target (0: at once)"));
    f.push_back(EL_NUM("walls.massFactor", config.walls.massFactor, "(0, inf)", "wall mass factor"));
    f.push_back(EL_NUM("walls.damping", config.walls.damping, "[0, inf)", "absolute wall damping"));
    f.push_back(EL_NUM("walls.dampingRatio", config.walls.dampingRatio, "[0, inf)", "wall damping ratio"));
    // relaxation
    f.push_back(
        enumField<Relaxation>("relaxation.method", "how the sample is brought to rest", kRelaxation,
                              [](Experiment& e) -> Relaxation& { return e.config.relaxation.method; }));
    f.push_back(
        EL_NUM("relaxation.viscousZeta", config.relaxation.viscousZeta, "[0, inf)", "viscous damping ratio"));
    f.push_back(
        EL_NUM("relaxation.localLambda", config.relaxation.localLambda, "[0, 1)", "Cundall's lambda"));
    f.push_back(EL_INT("relaxation.fireNMin", config.relaxation.fireNMin, "[0, 1000]", "FIRE N_min"));
    f.push_back(EL_NUM("relaxation.fireFInc", config.relaxation.fireFInc, "[1, 2]", "FIRE f_inc"));
    f.push_back(EL_NUM("relaxation.fireFDec", config.relaxation.fireFDec, "(0, 1)", "FIRE f_dec"));
    f.push_back(EL_NUM("relaxation.fireAlpha0", config.relaxation.fireAlpha0, "(0, 1)", "FIRE alpha_start"));
    f.push_back(EL_NUM("relaxation.fireFAlpha", config.relaxation.fireFAlpha, "(0, 1]", "FIRE f_alpha"));
    f.push_back(EL_NUM("relaxation.fireDtMaxFactor", config.relaxation.fireDtMaxFactor, "[1, 10]",
                       "FIRE dt_max / dt0"));
    f.push_back(
        EL_INT("relaxation.fire2Delay", config.relaxation.fire2Delay, "[0, 1000]", "FIRE 2.0 N_delay"));
    f.push_back(
        EL_NUM("relaxation.fire2Alpha0", config.relaxation.fire2Alpha0, "(0, 1)", "FIRE 2.0 alpha_start"));
    f.push_back(EL_NUM("relaxation.fire2DtMaxFactor", config.relaxation.fire2DtMaxFactor, "[1, 20]",
                       "FIRE 2.0 dt_max / dt0"));
    f.push_back(EL_NUM("relaxation.fire2DtMinFactor", config.relaxation.fire2DtMinFactor, "(0, 1]",
                       "FIRE 2.0 dt_min / dt0"));
    f.push_back(EL_NUM("relaxation.preloadLevel", config.relaxation.preloadLevel, "[0, 0.1]",
                       "preload at this p R / Kn first (0: off)"));
    f.push_back(
        EL_INT("relaxation.preloadStages", config.relaxation.preloadStages, "[1, 20]", "preload stages"));
    f.push_back(EL_NUM("relaxation.preloadTolerance", config.relaxation.preloadTolerance, "(0, 1]",
                       "preload stage tolerance"));
    // tolerances
    f.push_back(EL_NUM("tolerances.unbalancedForce", config.tolerances.unbalancedForce, "(0, inf)",
                       "mean |net force| / mean |contact force| at equilibrium"));
    f.push_back(EL_NUM("tolerances.kineticRatio", config.tolerances.kineticRatio, "(0, inf)",
                       "E_kin / E_elastic at equilibrium (rattlers excluded)"));
    f.push_back(EL_NUM("tolerances.wallStress", config.tolerances.wallStress, "(0, inf)",
                       "max relative wall stress error at equilibrium"));
    f.push_back(EL_INT("tolerances.checkInterval", config.tolerances.checkInterval, "[1, 1e6]",
                       "steps between checks"));
    f.push_back(EL_INT("tolerances.maxSteps", config.tolerances.maxSteps, "[1, 1e15]",
                       "step limit (the run is then reported as not converged)"));
    // integration
    f.push_back(EL_NUM("integration.dtFactor", config.integration.dtFactor, "(0, 0.5]",
                       "time step = dtFactor * critical step (lightest sphere, stiffest contact)"));
    f.push_back(EL_NUM("integration.dt", config.integration.dt, "[0, inf)", "fixed time step if > 0"));
    f.push_back(
        EL_NUM("integration.skin", config.integration.skin, "(0, 2]", "Verlet skin in mean diameters"));
    f.push_back(EL_INT("integration.lanes", config.integration.lanes, "[1, 64]",
                       "parts the contact loop is split into; cores no sample takes run them on threads (the "
                       "result depends on the lanes, not the threads)"));
    f.push_back(
        EL_BOOL("integration.sortSpheres", config.integration.sortSpheres, "cell-sort spheres in memory"));
    f.push_back(
        Field{"integration.gravity", Kind::Vector3, "(0, 0, 0) with the sweep's stress-controlled walls",
              "gravity vector (none; six stress-controlled walls cannot carry a weight)",
              [](const Experiment& e) {
                auto& g = e.config.integration.gravity;
                return QJsonValue(QJsonArray{g.x, g.y, g.z});
              },
              [](Experiment& e, const QJsonValue& v) {
                auto a = v.toArray();
                e.config.integration.gravity = Vec3{a[0].toDouble(), a[1].toDouble(), a[2].toDouble()};
              }});
    f.push_back(EL_BOOL("integration.exactEnergyBooks", config.integration.exactEnergyBooks,
                        "book every dissipation mechanism exactly (costs ~20%)"));
    f.push_back(EL_INT("integration.checkpointInterval", config.integration.checkpointInterval, "[1, 1e15]",
                       "steps between in-memory checkpoints (blow-up rollback)"));
    // sweep
    f.push_back(Field{"sweep.pressures", Kind::NumberList, "each > 0",
                      "explicit pressures (overrides pressureFrom/To/Count when not empty)",
                      [](const Experiment& e) {
                        QJsonArray a;
                        for (double p : e.sweep.pressures) a.append(p);
                        return QJsonValue(a);
                      },
                      [](Experiment& e, const QJsonValue& v) {
                        e.sweep.pressures.clear();
                        for (auto x : v.toArray()) e.sweep.pressures.push_back(x.toDouble());
                      }});
    f.push_back(EL_NUM("sweep.pressureFrom", sweep.pressureFrom, "(0, inf)", "lowest pressure"));
    f.push_back(EL_NUM("sweep.pressureTo", sweep.pressureTo, "[pressureFrom, inf)", "highest pressure"));
    f.push_back(
        EL_INT("sweep.pressureCount", sweep.pressureCount, "[1, 1000]", "pressures, spaced geometrically"));
    f.push_back(EL_INT("sweep.samples", sweep.samples, "[1, 10000]", "random samples per pressure"));
    f.push_back(EL_INT("sweep.seed", sweep.seed, "[0, 2^53]", "base seed of the lattice thinnings"));
    // statistics
    f.push_back(EL_NUM("statistics.wallLayer", statistics.wallLayer,
                       "[0, half the sample's smallest side), in diameters",
                       "leave out of the statistics the sphere-sphere contacts within this many diameters "
                       "of a wall (0: every contact)"));
    // outputs
    f.push_back(EL_BOOL("outputs.elastons", outputs.elastons, "write samples/<id>/elastons.csv"));
    f.push_back(EL_BOOL("outputs.state", outputs.state, "write samples/<id>/state.h5"));
    f.push_back(
        EL_BOOL("outputs.network", outputs.network,
                "write samples/<id>/network.vtkhdf (spheres and contact network; ParaView opens it)"));
    f.push_back(EL_BOOL("outputs.figures", outputs.figures, "write figures/*.png and *.svg"));
    f.push_back(
        EL_BOOL("outputs.image3d", outputs.image3d, "write figures/force_network.png (needs a display)"));
    f.push_back(EL_BOOL("outputs.report", outputs.report, "write report.html"));
    f.push_back(EL_INT("outputs.bootstrapReplicas", outputs.bootstrapReplicas, "[0, 100000]",
                       "parametric-bootstrap replicas per pressure for KS p-values (0: none)"));
    f.push_back(EL_INT("outputs.figureWidth", outputs.figureWidth, "[200, 8000]", "figure width in pixels"));
    f.push_back(
        EL_INT("outputs.figureHeight", outputs.figureHeight, "[150, 8000]", "figure height in pixels"));
    return f;
  }();
  return fields;
}

const Field* findField(const std::string& key) {
  for (auto& f : registry())
    if (f.key == key) return &f;
  return nullptr;
}

std::string closestKey(const std::string& key) {
  // Levenshtein distance: suggest a key for a typo.
  auto dist = [](const std::string& a, const std::string& b) {
    std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j)
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::string best;
  std::size_t bestD = 4;
  for (auto& f : registry()) {
    // The distance is at least the difference in length: a key of a megabyte costs no comparison.
    if ((key.size() > f.key.size() ? key.size() - f.key.size() : f.key.size() - key.size()) >= bestD)
      continue;
    const std::size_t d = dist(key, f.key);
    if (d < bestD) bestD = d, best = f.key;
  }
  return best;
}

void setChecked(Experiment& e, const Field& f, const QJsonValue& v, const std::string& where) {
  auto wrongType = [&]() {
    return PipelineError(where + "key '" + f.key + "': expected " + kindName(f.kind) + ", got " +
                         jsonTypeName(v));
  };
  switch (f.kind) {
    case Kind::Number:
      if (!v.isDouble()) throw wrongType();
      break;
    case Kind::Integer: {
      if (!v.isDouble()) throw wrongType();
      const double x = v.toDouble();
      if (x != std::floor(x) || std::fabs(x) > 9007199254740992.0)
        throw PipelineError(where + "key '" + f.key + "' = " + text::shortest(x) +
                            ": expected an integer, accepted " + f.range);
      if (x < 0)
        throw PipelineError(where + "key '" + f.key + "' = " + std::to_string(static_cast<long long>(x)) +
                            " is out of range: accepted " + f.range);
      break;
    }
    case Kind::Boolean:
      if (!v.isBool()) throw wrongType();
      break;
    case Kind::String:
      if (!v.isString()) throw wrongType();
      break;
    case Kind::Vector3: {
      if (!v.isArray() || v.toArray().size() != 3) throw wrongType();
      for (auto x : v.toArray())
        if (!x.isDouble()) throw wrongType();
      break;
    }
    case Kind::NumberList:
      if (!v.isArray()) throw wrongType();
      for (auto x : v.toArray())
        if (!x.isDouble()) throw wrongType();
      break;
  }
  try {
    f.set(e, v);
  } catch (const PipelineError& err) {
    throw PipelineError(where + err.what());
  }
}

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

std::string numberText(double x) {
  return text::format("%.17g", x);
}

std::string valueText(const QJsonValue& v) {
  if (v.isDouble()) return text::format("%g", v.toDouble());
  if (v.isBool()) return v.toBool() ? "true" : "false";
  if (v.isString()) return "\"" + v.toString().toStdString() + "\"";
  return QJsonDocument(v.toArray()).toJson(QJsonDocument::Compact).toStdString();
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

std::vector<double> Experiment::pressures() const {
  std::vector<double> p = sweep.pressures;
  if (p.empty()) {
    const int n = sweep.pressureCount;
    for (int i = 0; i < n; ++i) {
      const double t = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
      p.push_back(sweep.pressureFrom * std::pow(sweep.pressureTo / sweep.pressureFrom, t));
    }
    if (n >= 2) p.back() = sweep.pressureTo;
  }
  std::sort(p.begin(), p.end());
  return p;
}

void Experiment::validate() const {
  auto bad = [](const std::string& key, const std::string& value, const std::string& range) {
    throw PipelineError("key '" + key + "' = " + value + " is out of range: accepted " + range);
  };
  try {
    sample.validate();
    config.validate();
  } catch (const InvalidParameter& e) {
    throw PipelineError(std::string("key ") + e.what());
  }
  {
    int nx = 0, ny = 0, nz = 0;
    hcpDimensions(sample, nx, ny, nz);
    const long long sites = static_cast<long long>(nx) * ny * nz;
    if (sample.targetCount > sites)
      bad("sample.targetCount", std::to_string(sample.targetCount),
          "[0, " + std::to_string(sites) + "] (the lattice sites of this " + numberText(sample.lx) + " x " +
              numberText(sample.ly) + " x " + numberText(sample.lz) + " box)");
  }
  for (std::size_t i = 0; i < 3; ++i)
    if (!(stressRatio[i] >= 0) || !std::isfinite(stressRatio[i]))
      bad("walls.stressRatio[" + std::to_string(i) + "]", numberText(stressRatio[i]), "[0, inf)");
  if (!(stressRatio[0] + stressRatio[1] + stressRatio[2] > 0))
    bad("walls.stressRatio", "[0,0,0]", "at least one component > 0");
  for (std::size_t i = 0; i < sweep.pressures.size(); ++i)
    if (!(sweep.pressures[i] > 0) || !std::isfinite(sweep.pressures[i]))
      bad("sweep.pressures[" + std::to_string(i) + "]", numberText(sweep.pressures[i]), "(0, inf)");
  if (sweep.pressures.empty()) {
    if (!(sweep.pressureFrom > 0) || !std::isfinite(sweep.pressureFrom))
      bad("sweep.pressureFrom", numberText(sweep.pressureFrom), "(0, inf)");
    if (!(sweep.pressureTo >= sweep.pressureFrom) || !std::isfinite(sweep.pressureTo))
      bad("sweep.pressureTo", numberText(sweep.pressureTo), "[sweep.pressureFrom, inf)");
    if (sweep.pressureCount < 1 || sweep.pressureCount > 1000)
      bad("sweep.pressureCount", std::to_string(sweep.pressureCount), "[1, 1000]");
  }
  if (sweep.samples < 1 || sweep.samples > 10000)
    bad("sweep.samples", std::to_string(sweep.samples), "[1, 10000]");
  {
    const double half = 0.5 * std::min({sample.lx, sample.ly, sample.lz});
    if (!(statistics.wallLayer >= 0) || !(statistics.wallLayer < half))
      bad("statistics.wallLayer", numberText(statistics.wallLayer),
          "[0, " + numberText(half) + ") diameters (less than half the smallest side of this " +
              numberText(sample.lx) + " x " + numberText(sample.ly) + " x " + numberText(sample.lz) +
              " box)");
  }
  if (outputs.bootstrapReplicas < 0 || outputs.bootstrapReplicas > 100000)
    bad("outputs.bootstrapReplicas", std::to_string(outputs.bootstrapReplicas), "[0, 100000]");
  if (outputs.figureWidth < 200 || outputs.figureWidth > 8000)
    bad("outputs.figureWidth", std::to_string(outputs.figureWidth), "[200, 8000]");
  if (outputs.figureHeight < 150 || outputs.figureHeight > 8000)
    bad("outputs.figureHeight", std::to_string(outputs.figureHeight), "[150, 8000]");
  if (config.walls.mode != WallMode::StressControlled)
    throw PipelineError("key 'walls.mode' = \"" + kWallMode.of(config.walls.mode) +
                        "\" is not accepted by `elaston run`: a pressure sweep needs \"stress\"");
}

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

void applySetting(Experiment& e, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw PipelineError("--set '" + assignment + "': expected key=value, e.g. --set material.kn=2e4");
  const std::string key = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  const Field* f = findField(key);
  if (!f) {
    const std::string hint = closestKey(key);
    throw PipelineError("--set: unknown key '" + key + "'" +
                        (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  // The value in JSON syntax; a bare word (not a number, boolean or array) is taken as a string.
  const std::string wrapped = "{\"v\": " + value + "}";
  QJsonParseError perr;
  QJsonDocument doc = QJsonDocument::fromJson(QByteArray::fromStdString(wrapped), &perr);
  QJsonValue v;
  if (perr.error == QJsonParseError::NoError && doc.isObject())
    v = doc.object().value("v");
  else
    v = QJsonValue(QString::fromStdString(value));
  Experiment next = e;
  setChecked(next, *f, v, "--set ");
  try {
    next.validate();
  } catch (const PipelineError& err) {
    throw PipelineError(std::string("--set ") + err.what());
  }
  e = next;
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

std::vector<KeyDoc> experimentKeys() {
  // The defaults a run gets: `elaston run` starts from the paper preset when no --preset is given.
  const Experiment d = preset("paper");
  std::vector<KeyDoc> r;
  for (auto& f : registry()) {
    KeyDoc k{f.key, kindName(f.kind), valueText(f.get(d)), f.range, f.doc, {}};
    for (auto& name : presetNames()) {
      if (name == "paper") continue;
      const std::string v = valueText(f.get(preset(name)));
      if (v != k.defaultValue) k.otherPresets += (k.otherPresets.empty() ? "" : ", ") + name + ": " + v;
    }
    r.push_back(std::move(k));
  }
  return r;
}

}  // namespace elaston::pipeline
