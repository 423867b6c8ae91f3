#include "window/control_panel.h"

#include <QCheckBox>
#include <QComboBox>
#include <QEvent>
#include <QFormLayout>
#include <QGroupBox>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>
#include <cmath>
#include <exception>
#include <limits>

#include "elaston/sample.h"
#include "elaston/text/numbers.h"

namespace elaston::window {

// ---- LogSpinBox
// --------------------------------------------------------------------------------------------

LogSpinBox::LogSpinBox(QWidget* parent) : QDoubleSpinBox(parent) {
  setDecimals(12);  // the value keeps full precision; the text is formatted by textFromValue
  setKeyboardTracking(false);
  setAccelerated(true);
}

void LogSpinBox::stepBy(int steps) {
  const double v = value() * std::pow(factor_, steps);
  setValue(std::clamp(v, minimum(), maximum()));
  emit editingFinished();
}

QString LogSpinBox::textFromValue(double value) const {
  return QString::number(value, 'g', 6);
}

double LogSpinBox::valueFromText(const QString& text) const {
  QString t = text;
  t.remove(suffix()).remove(prefix());
  return locale().toDouble(t.trimmed());
}

QValidator::State LogSpinBox::validate(QString& input, int&) const {
  QString t = input;
  t.remove(suffix()).remove(prefix());
  t = t.trimmed();
  if (t.isEmpty() || t == "-" || t == "+" || t.endsWith('e') || t.endsWith('E') || t.endsWith("e-") ||
      t.endsWith("e+") || t.endsWith('.'))
    return QValidator::Intermediate;
  bool ok = false;
  const double v = locale().toDouble(t, &ok);
  if (!ok) {
    // Accept the C locale too (1e-4 typed with a dot in any locale).
    const double c = t.toDouble(&ok);
    if (!ok) return QValidator::Invalid;
    return (c >= minimum() && c <= maximum()) ? QValidator::Acceptable : QValidator::Intermediate;
  }
  return (v >= minimum() && v <= maximum()) ? QValidator::Acceptable : QValidator::Intermediate;
}

// ---- helpers
// -----------------------------------------------------------------------------------------------

std::vector<std::string> relaxationMethodNames() {
  std::vector<std::string> names;
  for (const auto& k : pipeline::experimentKeys()) {
    if (k.key != "relaxation.method") continue;
    // range: one of "fire", "dashpot", ...
    const std::string& r = k.range;
    std::size_t p = 0;
    while ((p = r.find('"', p)) != std::string::npos) {
      const std::size_t q = r.find('"', p + 1);
      if (q == std::string::npos) break;
      names.push_back(r.substr(p + 1, q - p - 1));
      p = q + 1;
    }
  }
  if (names.empty()) names = {relaxationName(Relaxation::Fire)};
  return names;
}

namespace {

QString rangeTip(const QString& what, double lo, double hi, const QString& effect) {
  return QStringLiteral("<b>%1</b><br>Accepted: %2 to %3.<br>%4")
      .arg(what, QString::number(lo, 'g', 6), QString::number(hi, 'g', 6), effect);
}

LogSpinBox* logBox(QWidget* parent, double lo, double hi, double factor) {
  auto* b = new LogSpinBox(parent);
  b->setRange(lo, hi);
  b->setStepFactor(factor);
  return b;
}

}  // namespace

// ---- TypedValueGuard
// ------------------------------------------------------------------------------------------

namespace {
struct BoxRange {
  QString lo, hi, value;  // as the message writes them: integers in full ("2147483647"), others as %g
  QString prefix, suffix;
};
QString number(double v) {
  return QString::number(v, 'g', 6);
}
BoxRange rangeOf(const QAbstractSpinBox* box) {
  if (auto* d = qobject_cast<const QDoubleSpinBox*>(box))
    return {number(d->minimum()), number(d->maximum()), number(d->value()), d->prefix(), d->suffix()};
  if (auto* i = qobject_cast<const QSpinBox*>(box))
    return {QString::number(i->minimum()), QString::number(i->maximum()), QString::number(i->value()),
            i->prefix(), i->suffix()};
  return {};
}
}  // namespace

TypedValueGuard::TypedValueGuard(Report report, QObject* parent)
    : QObject(parent), report_(std::move(report)) {}

void TypedValueGuard::watch(QAbstractSpinBox* box, const QString& name) {
  names_.insert(box, name);
  box->installEventFilter(this);
  // A keystroke the field's validator refuses (e.g. "1.7" in a field that ends at 1) does nothing in Qt.
  if (auto* edit = box->findChild<QLineEdit*>()) {
    connect(edit, &QLineEdit::inputRejected, this, [this, box] {
      const BoxRange r = rangeOf(box);
      report_(tr("%1 accepts %2 to %3: that key was refused.").arg(names_.value(box), r.lo, r.hi));
    });
  }
}

bool TypedValueGuard::reportTyped(QAbstractSpinBox* box) {
  auto* edit = box->findChild<QLineEdit*>();
  if (!edit) return false;
  QString text = edit->text();
  int pos = edit->cursorPosition();
  if (box->validate(text, pos) == QValidator::Acceptable) return false;
  const BoxRange r = rangeOf(box);
  QString shown = text;
  if (!r.suffix.isEmpty()) shown.remove(r.suffix);
  if (!r.prefix.isEmpty()) shown.remove(r.prefix);
  shown = shown.trimmed();
  const QString name = names_.value(box);
  const QString what = shown.isEmpty() ? tr("an empty %1").arg(name) : tr("%1 = %2").arg(name, shown);
  report_(tr("Refused: %1; accepted: %2 to %3. Kept %4.").arg(what, r.lo, r.hi, r.value));
  return true;
}

bool TypedValueGuard::eventFilter(QObject* watched, QEvent* event) {
  if (auto* box = qobject_cast<QAbstractSpinBox*>(watched); box && names_.contains(box)) {
    if (event->type() == QEvent::FocusOut) {
      reportTyped(box);  // Qt then puts the old value back
    } else if (event->type() == QEvent::KeyPress) {
      const int key = static_cast<QKeyEvent*>(event)->key();
      if ((key == Qt::Key_Return || key == Qt::Key_Enter) && reportTyped(box)) return true;
    }
  }
  return QObject::eventFilter(watched, event);
}

// ---- ControlPanel
// ------------------------------------------------------------------------------------------

ControlPanel::ControlPanel(QWidget* parent) : QWidget(parent) {
  // Which sample the window shows: a study's sample opened from its state.h5 keeps its own id and
  // lattice seed, which the sample fields below (a base seed, sample 0 of its sweep) cannot show.
  shownSample_ = new QLabel(this);
  shownSample_->setObjectName("shownSample");
  shownSample_->setWordWrap(true);
  shownSample_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  shownSample_->setToolTip(
      tr("The sample shown: its id (pressure and sample index in its sweep), its target "
         "pressure and the seed of its lattice."));

  auto* live = new QGroupBox(tr("Live (applied to the running sample)"), this);
  auto* liveForm = new QFormLayout(live);
  liveForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  pressure_ = logBox(live, 1e-4, 1e6, std::pow(10.0, 0.25));
  pressure_->setToolTip(rangeTip(tr("Confining pressure p"), 1e-4, 1e6,
                                 tr("The six walls are loaded by p times the stress ratio; the change "
                                    "starts a new ramp from the current load.")));
  liveForm->addRow(tr("Pressure p"), pressure_);

  kn_ = logBox(live, 1.0, 1e9, std::pow(10.0, 0.25));
  kn_->setToolTip(rangeTip(tr("Normal contact stiffness Kn"), 1.0, 1e9,
                           tr("Applied at once; the automatic time step follows, the change in stored "
                              "energy is booked.")));
  liveForm->addRow(tr("Stiffness Kn"), kn_);

  // True triaxial: sigma_i = p * ratio_i (the letter's test is hydrostatic, 1 : 1 : 1).
  auto* ratioRow = new QWidget(live);
  auto* rl = new QHBoxLayout(ratioRow);
  rl->setContentsMargins(0, 0, 0, 0);
  rl->setSpacing(2);
  // One row across both columns of the form: label and three fields beside each other would widen the
  // panel (and the window's minimum) by ~40 px.
  rl->addWidget(new QLabel(tr("σ / p  x : y : z"), ratioRow));
  rl->addSpacing(6);
  const char* axes[3] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    auto* b = ratio_[a] = new QDoubleSpinBox(ratioRow);
    // Up to 1000: a saved experiment's ratio must show as it is (a clamped box would change it on the
    // next edit). The boxes share the row's width: their own size hints would widen the panel.
    b->setRange(0.0, 1000.0);
    b->setDecimals(2);
    b->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    b->setMinimumWidth(44);
    b->setSingleStep(0.1);
    b->setValue(1.0);
    b->setKeyboardTracking(false);
    b->setButtonSymbols(QAbstractSpinBox::NoButtons);
    b->setToolTip(rangeTip(tr("Principal stress along %1 over p").arg(QLatin1String(axes[a])), 0, 1000,
                           tr("The walls normal to %1 are loaded by p times this; 1 : 1 : 1 is hydrostatic, "
                              "at least one must be > 0.")
                               .arg(QLatin1String(axes[a]))));
    if (a > 0) rl->addWidget(new QLabel(QStringLiteral(":"), ratioRow));
    rl->addWidget(b, 1);
  }
  liveForm->addRow(ratioRow);

  tolUnbalanced_ = logBox(live, 1e-8, 0.5, std::sqrt(10.0));
  tolUnbalanced_->setToolTip(rangeTip(tr("Tolerance on the unbalanced force ratio"), 1e-8, 0.5,
                                      tr("mean |net force| / mean |contact force| at equilibrium.")));
  liveForm->addRow(tr("Unbalanced force tol."), tolUnbalanced_);

  tolKinetic_ = logBox(live, 1e-12, 0.5, std::sqrt(10.0));
  tolKinetic_->setToolTip(rangeTip(tr("Tolerance on the kinetic/elastic energy ratio"), 1e-12, 0.5,
                                   tr("E_kin of the load-bearing spheres and walls / E_elastic.")));
  liveForm->addRow(tr("Energy ratio tol."), tolKinetic_);

  auto* sample = new QGroupBox(tr("Sample (changes rebuild it)"), this);
  auto* sampleForm = new QFormLayout(sample);
  sampleForm->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);

  size_ = new QDoubleSpinBox(sample);
  size_->setRange(2.0, 40.0);
  size_->setDecimals(1);
  size_->setSingleStep(1.0);
  size_->setSuffix(tr(" d"));
  size_->setKeyboardTracking(false);
  size_->setToolTip(rangeTip(tr("Lattice size L (cube edge in sphere diameters)"), 2, 40,
                             tr("L = 5 gives 150 sites, 10 gives 1320, 23 gives 16744.")));
  sampleForm->addRow(tr("Lattice size L"), size_);

  keep_ = new QDoubleSpinBox(sample);
  keep_->setRange(0.05, 1.0);
  keep_->setDecimals(3);
  keep_->setSingleStep(0.05);
  keep_->setKeyboardTracking(false);
  keep_->setToolTip(rangeTip(tr("Thinning: fraction of lattice sites kept"), 0.05, 1,
                             tr("Each site is kept with this probability (the letter: 0.8).")));
  sampleForm->addRow(tr("Kept fraction"), keep_);

  seed_ = new QSpinBox(sample);
  seed_->setRange(1, std::numeric_limits<int>::max());
  seed_->setKeyboardTracking(false);
  seed_->setToolTip(rangeTip(tr("Base seed of the thinning"), 1, std::numeric_limits<int>::max(),
                             tr("The lattice seed is that of sample 0 of a sweep with this seed, so the "
                                "live sample equals sample p.._s00 of `elaston run`.")));
  sampleForm->addRow(tr("Base seed"), seed_);

  method_ = new QComboBox(sample);
  for (const auto& n : relaxationMethodNames()) method_->addItem(QString::fromStdString(n));
  method_->setToolTip(
      tr("<b>Relaxation method</b><br>dashpot: contact dashpots only (the letter); viscous: "
         "global viscous damping; local: Cundall's local damping; fire: the FIRE minimiser."));
  sampleForm->addRow(tr("Relaxation"), method_);

  auto* frictionRow = new QWidget(sample);
  auto* fl = new QHBoxLayout(frictionRow);
  fl->setContentsMargins(0, 0, 0, 0);
  friction_ = new QCheckBox(tr("on, μ ="), frictionRow);
  mu_ = new QDoubleSpinBox(frictionRow);
  mu_->setRange(0.01, 2.0);
  mu_->setDecimals(3);
  mu_->setSingleStep(0.05);
  mu_->setValue(0.3);
  mu_->setKeyboardTracking(false);
  friction_->setToolTip(
      tr("<b>Coulomb friction</b><br>Off: frictionless spheres (no rotation, no contact "
         "history), as in the letter."));
  mu_->setToolTip(rangeTip(tr("Friction coefficient μ"), 0.01, 2, tr("Used when friction is on.")));
  fl->addWidget(friction_);
  fl->addWidget(mu_, 1);
  sampleForm->addRow(tr("Friction"), frictionRow);

  derived_ = new QLabel(sample);
  derived_->setWordWrap(true);
  derived_->setStyleSheet("color: palette(mid);");
  sampleForm->addRow(derived_);

  auto* run = new QGroupBox(tr("Stepping"), this);
  auto* runForm = new QFormLayout(run);
  stepSize_ = new QSpinBox(run);
  stepSize_->setRange(1, 1000000);
  stepSize_->setValue(100);
  stepSize_->setToolTip(rangeTip(tr("Steps per single step (Step action)"), 1, 1e6, QString()));
  runForm->addRow(tr("Steps per Step"), stepSize_);

  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
  message_->hide();
  message_->setObjectName("panelMessage");

  auto* layout = new QVBoxLayout(this);
  layout->addWidget(shownSample_);
  layout->addWidget(live);
  layout->addWidget(sample);
  layout->addWidget(run);
  layout->addWidget(message_);
  layout->addStretch(1);

  rebuildTimer_ = new QTimer(this);
  rebuildTimer_->setSingleShot(true);
  rebuildTimer_->setInterval(300);
  connect(rebuildTimer_, &QTimer::timeout, this, &ControlPanel::rebuildRequested);

  for (QDoubleSpinBox* b : {pressure_, kn_, tolUnbalanced_, tolKinetic_, ratio_[0], ratio_[1], ratio_[2]})
    connect(b, &QDoubleSpinBox::valueChanged, this, [this, b] { liveEdited(b); });
  for (QDoubleSpinBox* b : {size_, keep_, mu_})
    connect(b, &QDoubleSpinBox::valueChanged, this, [this, b] { sampleEdited(b); });
  connect(seed_, &QSpinBox::valueChanged, this, [this] { sampleEdited(seed_); });
  connect(method_, &QComboBox::currentIndexChanged, this, [this] { sampleEdited(method_); });
  connect(friction_, &QCheckBox::toggled, this, [this](bool on) {
    mu_->setEnabled(on);
    sampleEdited(friction_);
  });

  auto* typed = new TypedValueGuard([this](const QString& m) { showMessage(m, true); }, this);
  typed->watch(pressure_, tr("Pressure p"));
  typed->watch(kn_, tr("Stiffness Kn"));
  typed->watch(tolUnbalanced_, tr("Unbalanced force tol."));
  typed->watch(tolKinetic_, tr("Energy ratio tol."));
  typed->watch(ratio_[0], tr("σx / p"));
  typed->watch(ratio_[1], tr("σy / p"));
  typed->watch(ratio_[2], tr("σz / p"));
  typed->watch(size_, tr("Lattice size L"));
  typed->watch(keep_, tr("Kept fraction"));
  typed->watch(seed_, tr("Seed"));
  typed->watch(mu_, tr("Friction μ"));
  typed->watch(stepSize_, tr("Steps per Step"));

  setSetup(presetSetup("paper"));
}

void ControlPanel::setSetup(const SessionSetup& setup) {
  updating_ = true;
  shown_ = setup;
  const auto& e = setup.experiment;
  pressure_->setValue(setup.task.pressure);
  kn_->setValue(e.config.material.kn);
  tolUnbalanced_->setValue(e.config.tolerances.unbalancedForce);
  tolKinetic_->setValue(e.config.tolerances.kineticRatio);
  for (int a = 0; a < 3; ++a) {
    ratio_[a]->setValue(e.stressRatio[static_cast<std::size_t>(a)]);
    ratioInBox_[static_cast<std::size_t>(a)] = ratio_[a]->value();  // rounded to the box's decimals
  }
  size_->setValue(e.sample.lx);
  keep_->setValue(e.sample.keep);
  seed_->setValue(static_cast<int>(std::min<std::uint64_t>(e.sweep.seed, std::numeric_limits<int>::max())));
  const int m = method_->findText(QString::fromLatin1(relaxationName(e.config.relaxation.method)));
  if (m >= 0) method_->setCurrentIndex(m);
  friction_->setChecked(e.config.material.mu > 0);
  if (e.config.material.mu > 0) mu_->setValue(e.config.material.mu);
  mu_->setEnabled(e.config.material.mu > 0);
  updating_ = false;
  updateDerived();
}

SessionSetup ControlPanel::setup() const {
  SessionSetup s = shown_;
  auto& e = s.experiment;
  e.config.material.kn = kn_->value();
  e.config.tolerances.unbalancedForce = tolUnbalanced_->value();
  e.config.tolerances.kineticRatio = tolKinetic_->value();
  // A ratio the box shows rounded (1.2345 as 1.23) or clamped stays as it is until the user changes it.
  for (int a = 0; a < 3; ++a)
    if (ratio_[a]->value() != ratioInBox_[static_cast<std::size_t>(a)])
      e.stressRatio[static_cast<std::size_t>(a)] = ratio_[a]->value();
  if (size_->value() != shown_.experiment.sample.lx) e.sample.lx = e.sample.ly = e.sample.lz = size_->value();
  e.sample.keep = keep_->value();
  e.sweep.seed = static_cast<std::uint64_t>(seed_->value());
  pipeline::applySetting(e, "relaxation.method=\"" + method_->currentText().toStdString() + "\"");
  e.config.material.mu = friction_->isChecked() ? mu_->value() : 0.0;
  const bool sampleSame = e.sample.lx == shown_.experiment.sample.lx &&
                          e.sample.keep == shown_.experiment.sample.keep &&
                          e.sweep.seed == shown_.experiment.sweep.seed;
  if (!sampleSame) s.task = liveTask(e, pressure_->value());
  s.task.pressure = pressure_->value();
  return s;
}

std::int64_t ControlPanel::stepSize() const {
  return stepSize_->value();
}

void ControlPanel::showMessage(const QString& message, bool error) {
  message_->setText(message);
  message_->setStyleSheet(error ? "QLabel { color: #b00020; border: 1px solid #e0a0a8; background: #fff4f5; "
                                  "padding: 4px; border-radius: 3px; }"
                                : "QLabel { color: palette(text); padding: 4px; }");
  message_->setVisible(!message.isEmpty());
}

bool ControlPanel::accept(QWidget* source) {
  SessionSetup candidate;
  try {
    candidate = setup();
    if (!(candidate.task.pressure > 0) || !std::isfinite(candidate.task.pressure))
      throw std::invalid_argument("pressure must be > 0");
    candidate.experiment.validate();
    // The engine's own checks (the experiment's cover them, but the message of the engine names the field).
    candidate.experiment.config.validate();
    candidate.experiment.sample.validate();
  } catch (const std::exception& ex) {
    showMessage(tr("Refused: %1").arg(QString::fromUtf8(ex.what())), true);
    setSetup(shown_);  // put the refused value back
    if (source) source->setFocus();
    return false;
  }
  shown_ = candidate;
  showMessage(QString(), false);
  updateDerived();
  return true;
}

void ControlPanel::liveEdited(QWidget* source) {
  if (updating_) return;
  const double p0 = shown_.task.pressure, kn0 = shown_.experiment.config.material.kn;
  const Tolerances t0 = shown_.experiment.config.tolerances;
  const std::array<double, 3> r0 = shown_.experiment.stressRatio;
  if (!accept(source)) return;
  if (shown_.task.pressure != p0) emit pressureChanged(shown_.task.pressure);
  if (shown_.experiment.stressRatio != r0) emit stressRatioChanged(shown_.experiment.stressRatio);
  if (shown_.experiment.config.material.kn != kn0) emit knChanged(shown_.experiment.config.material.kn);
  const Tolerances& t = shown_.experiment.config.tolerances;
  if (t.unbalancedForce != t0.unbalancedForce || t.kineticRatio != t0.kineticRatio) emit tolerancesChanged(t);
}

void ControlPanel::sampleEdited(QWidget* source) {
  if (updating_) return;
  if (!accept(source)) return;
  rebuildTimer_->start();
}

void ControlPanel::updateDerived() {
  const auto& e = shown_.experiment;
  const pipeline::SampleTask& t = shown_.task;
  QString where;
  if (t.pressureIndex >= 0 && t.sampleIndex >= 0)
    where = tr(" (sample %1 of the sweep with base seed %2)").arg(t.sampleIndex).arg(e.sweep.seed);
  shownSample_->setText(tr("Sample %1: p = %2, lattice seed %3%4")
                            .arg(QString::fromStdString(t.id.empty() ? std::string("live") : t.id),
                                 QString::fromStdString(text::shortest(t.pressure)), QString::number(t.seed),
                                 where));
  int nx = 0, ny = 0, nz = 0;
  hcpDimensions(e.sample, nx, ny, nz);
  const long sites = static_cast<long>(nx) * ny * nz;
  const double ratio = shown_.task.pressure * e.sample.diameter / 2 / e.config.material.kn;
  derived_->setText(tr("%1 lattice sites, about %2 spheres kept; p R / Kn = %3")
                        .arg(sites)
                        .arg(std::lround(static_cast<double>(sites) * e.sample.keep))
                        .arg(QString::number(ratio, 'g', 3)));
}

}  // namespace elaston::window
