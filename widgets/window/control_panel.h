// The parameter panel of the workbench: live parameters (pressure, Kn, tolerances: sent to the running
// sample), sample parameters (lattice size, thinning, seed, relaxation method, friction: they rebuild the
// sample) and the step size. Every field refuses values outside its accepted range (shown in its
// tooltip); the assembled experiment is checked by Experiment::validate(), whose message is shown in
// the panel, and a refused value is put back. A typed value a field cannot take (out of its range, not a
// number, a refused keystroke) is named in the panel with the accepted range, not silently put back.
// GUI thread only.
#pragma once

#include <QDoubleSpinBox>
#include <QHash>
#include <QWidget>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "window/live_types.h"

class QAbstractSpinBox;
class QCheckBox;
class QComboBox;
class QLabel;
class QSpinBox;
class QTimer;

namespace elaston::window {

/// A spin box for quantities that span decades: shows "%g"-style numbers, steps multiply by a factor.
class LogSpinBox : public QDoubleSpinBox {
  Q_OBJECT

 public:
  explicit LogSpinBox(QWidget* parent = nullptr);
  void setStepFactor(double f) { factor_ = f; }
  void stepBy(int steps) override;
  QString textFromValue(double value) const override;
  double valueFromText(const QString& text) const override;
  QValidator::State validate(QString& input, int& pos) const override;

 private:
  double factor_ = 2.0;
};

/// Says what the user typed into a spin box when the box cannot take it -- out of its range, not a number,
/// a refused keystroke -- instead of letting Qt put the old value back without a word. The message names
/// the field, the typed text, the box's range and the value kept. Return on such text is taken (so a
/// dialog's default button does not go on with the old value) and the text stays to be corrected; leaving
/// the field puts the old value back, as Qt does.
class TypedValueGuard : public QObject {
  Q_OBJECT

 public:
  using Report = std::function<void(const QString& message)>;
  TypedValueGuard(Report report, QObject* parent);
  /// Watches a QSpinBox or QDoubleSpinBox (its range is read from it when a value is refused).
  void watch(QAbstractSpinBox* box, const QString& name);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// True when the box's text was refused (and reported).
  bool reportTyped(QAbstractSpinBox* box);
  Report report_;
  QHash<QObject*, QString> names_;
};

class ControlPanel : public QWidget {
  Q_OBJECT

 public:
  explicit ControlPanel(QWidget* parent = nullptr);

  /// Shows a setup (no signals are emitted).
  void setSetup(const SessionSetup& setup);
  /// The setup the controls describe now (the shown experiment with the controls' values).
  SessionSetup setup() const;
  /// Shows a validation message (empty: clears it).
  void showMessage(const QString& message, bool error);
  std::int64_t stepSize() const;

  QDoubleSpinBox* pressureBox() const { return pressure_; }
  QDoubleSpinBox* knBox() const { return kn_; }
  QDoubleSpinBox* unbalancedToleranceBox() const { return tolUnbalanced_; }
  QDoubleSpinBox* kineticToleranceBox() const { return tolKinetic_; }
  /// The principal stresses over p along x, y, z (1, 1, 1: hydrostatic).
  QDoubleSpinBox* stressRatioBox(int axis) const { return ratio_[axis]; }
  QDoubleSpinBox* sizeBox() const { return size_; }
  QDoubleSpinBox* keepBox() const { return keep_; }
  QSpinBox* seedBox() const { return seed_; }
  QComboBox* methodBox() const { return method_; }
  QCheckBox* frictionBox() const { return friction_; }
  QDoubleSpinBox* muBox() const { return mu_; }
  QSpinBox* stepSizeBox() const { return stepSize_; }
  /// The line naming the sample shown: its id, pressure and own lattice seed.
  QLabel* sampleLabel() const { return shownSample_; }

 signals:
  /// A live parameter was changed to a value the experiment accepts.
  void pressureChanged(double pressure);
  void knChanged(double kn);
  void stressRatioChanged(const std::array<double, 3>& ratio);
  void tolerancesChanged(const elaston::Tolerances& tolerances);
  /// A sample parameter changed (coalesced over 300 ms of edits): rebuild with setup().
  void rebuildRequested();

 private:
  bool accept(QWidget* source);
  void liveEdited(QWidget* source);
  void sampleEdited(QWidget* source);
  void updateDerived();

  SessionSetup shown_;
  bool updating_ = false;
  QDoubleSpinBox *pressure_, *kn_, *tolUnbalanced_, *tolKinetic_, *size_, *keep_, *mu_;
  std::array<QDoubleSpinBox*, 3> ratio_{};
  std::array<double, 3> ratioInBox_{1.0, 1.0, 1.0};  ///< what setSetup() put in the ratio boxes
  QSpinBox *seed_, *stepSize_;
  QComboBox* method_;
  QCheckBox* friction_;
  QLabel *derived_, *message_, *shownSample_;
  QTimer* rebuildTimer_;
};

/// The relaxation method names the experiment accepts ("fire", "dashpot", ...), from its key registry.
std::vector<std::string> relaxationMethodNames();

}  // namespace elaston::window
