#include "window/sweep_panel.h"

#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>
#include <cmath>
#include <exception>

#include "charts/qtcharts_figure_renderer.h"
#include "charts/sweep_chart.h"
#include "elaston/view3d/force_network_view.h"
#include "elaston/view3d/render_png.h"
#include "pipeline/files.h"
#include "pipeline/outputs.h"
#include "pipeline/parallel/thread_pool.h"
#include "pipeline/sample_run.h"
#include "pipeline/statefile/state_file.h"
#include "window/control_panel.h"
#include "window/sweep_runner.h"

namespace elaston::window {

SweepPanel::SweepPanel(QSettings* settings, const ControlPanel* controls,
                       const view3d::ForceNetworkView* view, QWidget* parent)
    : QWidget(parent), settings_(settings), controls_(controls), view_(view) {
  sweep_ = new SweepRunner(this);
  auto* sl = new QVBoxLayout(this);
  sweepChart_ = new charts::SweepChart;
  sl->addWidget(sweepChart_, 1);
  auto* row = new QHBoxLayout;
  sweepLabel_ =
      new QLabel(tr("No sweep yet: Sweep > Run sweep... runs one into a folder, as `elaston run` does."));
  sweepLabel_->setWordWrap(true);
  sweepLabel_->setObjectName("sweepStatus");
  sweepProgress_ = new QProgressBar;
  sweepProgress_->setRange(0, 1);
  sweepProgress_->setValue(0);
  auto* runSweep = new QPushButton(tr("Run sweep..."));
  cancelButton_ = new QPushButton(tr("Cancel"));
  cancelButton_->setObjectName("cancelSweepButton");
  row->addWidget(sweepProgress_, 1);
  row->addWidget(runSweep);
  row->addWidget(cancelButton_);
  sl->addLayout(row);
  sl->addWidget(sweepLabel_);
  connect(runSweep, &QPushButton::clicked, this, &SweepPanel::sweepDialog);
  connect(cancelButton_, &QPushButton::clicked, this, &SweepPanel::cancelSweep);
  connect(sweep_, &SweepRunner::progressed, this, &SweepPanel::onSweepProgress);
  connect(sweep_, &SweepRunner::samplePoint, sweepChart_, &charts::SweepChart::appendSample);
  connect(sweep_, &SweepRunner::finished, this, &SweepPanel::onSweepFinished);
  updateActions();
}

SweepPanel::~SweepPanel() {
  sweep_->cancel();
}

void SweepPanel::updateActions() {
  cancelButton_->setEnabled(sweep_->running());
  emit runningChanged();
}

bool SweepPanel::running() const {
  return sweep_->running();
}

bool SweepPanel::startSweep(const pipeline::Experiment& e, const QString& dir, int jobs, QString* error) {
  try {
    e.validate();
  } catch (const std::exception& ex) {
    if (error) *error = QString::fromUtf8(ex.what());
    return false;
  }
  if (!sweep_->start(e, dir.toStdString(), jobs)) {
    if (error) *error = tr("a sweep is running already");
    return false;
  }
  sweepChart_->clear();
  sweepNotes_.clear();
  sweepProgress_->setRange(0, static_cast<int>(pipeline::planSweep(e).size()));
  sweepProgress_->setValue(0);
  sweepLabel_->setText(tr("Sweep into %1: starting...").arg(dir));
  updateActions();
  return true;
}

void SweepPanel::cancelSweep() {
  if (!sweep_->running()) return;
  sweep_->cancel();
  sweepLabel_->setText(tr("Cancelling: the running samples stop at their next check..."));
}

void SweepPanel::onSweepProgress(const pipeline::SweepProgress& p) {
  sweepProgress_->setRange(0, static_cast<int>(p.total));
  sweepProgress_->setValue(static_cast<int>(p.done + p.failed));
  QString eta = p.etaSeconds >= 0 ? tr(", about %1 s left").arg(std::lround(p.etaSeconds)) : QString();
  sweepLabel_->setText(tr("%1 of %2 samples done (%3 read back, %4 failed, %5 running), %6 s%7")
                           .arg(p.done)
                           .arg(p.total)
                           .arg(p.skipped)
                           .arg(p.failed)
                           .arg(p.running)
                           .arg(std::lround(p.elapsedSeconds))
                           .arg(eta));
}

void SweepPanel::onSweepFinished() {
  updateActions();
  const auto out = sweep_->outcome();
  if (!out) return;
  // The study finished itself in the runner's thread (pipeline::Study::finish): only its result is shown.
  const SweepSummary s = SweepRunner::summarise(*out);
  sweepNotes_ << s.notes;
  sweepLabel_->setText(s.message);
  if (s.ok) {
    sweepChart_->setEnsemble(out->finish.analysis.ensemble);
    sweepProgress_->setValue(sweepProgress_->maximum());
  }
  emit sweepFinished(s.ok, s.message);
}

void SweepPanel::sweepDialog() {
  if (sweep_->running()) return;
  QDialog dlg(this);
  dlg.setWindowTitle(tr("Run a pressure sweep"));
  auto* form = new QFormLayout(&dlg);
  const pipeline::Experiment base = controls_->setup().experiment;
  auto* dirRow = new QWidget(&dlg);
  auto* dl = new QHBoxLayout(dirRow);
  dl->setContentsMargins(0, 0, 0, 0);
  auto* dirEdit =
      new QLineEdit(settings_->value("sweep/dir", QDir::homePath() + "/elaston-study").toString(), dirRow);
  auto* browse = new QPushButton(tr("Browse..."), dirRow);
  dl->addWidget(dirEdit, 1);
  dl->addWidget(browse);
  connect(browse, &QPushButton::clicked, &dlg, [&] {
    const QString d = QFileDialog::getExistingDirectory(&dlg, tr("Sweep folder"), dirEdit->text());
    if (!d.isEmpty()) dirEdit->setText(d);
  });
  form->addRow(tr("Output folder"), dirRow);
  auto* from = new LogSpinBox(&dlg);
  from->setRange(1e-4, 1e6);
  from->setValue(base.sweep.pressureFrom);
  auto* to = new LogSpinBox(&dlg);
  to->setRange(1e-4, 1e6);
  to->setValue(base.sweep.pressureTo);
  auto* count = new QSpinBox(&dlg);
  count->setRange(1, 1000);
  count->setValue(base.sweep.pressureCount);
  auto* samples = new QSpinBox(&dlg);
  samples->setRange(1, 10000);
  samples->setValue(base.sweep.samples);
  auto* jobs = new QSpinBox(&dlg);
  jobs->setRange(1, availableCores());
  jobs->setValue(jobs->maximum());
  auto* boots = new QSpinBox(&dlg);
  boots->setRange(0, 100000);
  boots->setValue(base.outputs.bootstrapReplicas);
  from->setToolTip(tr("Accepted: > 0"));
  to->setToolTip(tr("Accepted: >= the first pressure"));
  count->setToolTip(tr("Accepted: 1 to 1000 pressures, geometrically spaced"));
  samples->setToolTip(tr("Accepted: 1 to 10000 random samples per pressure"));
  boots->setToolTip(tr("Accepted: 0 to 100000 parametric-bootstrap replicas per pressure"));
  form->addRow(tr("First pressure"), from);
  form->addRow(tr("Last pressure"), to);
  form->addRow(tr("Pressures"), count);
  form->addRow(tr("Samples per pressure"), samples);
  form->addRow(tr("Samples at once"), jobs);
  form->addRow(tr("Bootstrap replicas"), boots);
  auto* note = new QLabel(tr("The sample, material and relaxation are those of the panel. A folder that "
                             "holds the same sweep is resumed."),
                          &dlg);
  note->setWordWrap(true);
  form->addRow(note);
  auto* err = new QLabel(&dlg);
  err->setObjectName("sweepDialogMessage");
  err->setStyleSheet("color: #b00020;");
  err->setWordWrap(true);
  form->addRow(err);
  auto* typed = new TypedValueGuard([err](const QString& m) { err->setText(m); }, &dlg);
  typed->watch(from, tr("First pressure"));
  typed->watch(to, tr("Last pressure"));
  typed->watch(count, tr("Pressures"));
  typed->watch(samples, tr("Samples per pressure"));
  typed->watch(jobs, tr("Samples at once"));
  typed->watch(boots, tr("Bootstrap replicas"));
  auto* bb = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
  bb->button(QDialogButtonBox::Ok)->setText(tr("Run"));
  form->addRow(bb);
  connect(bb, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
  connect(bb, &QDialogButtonBox::accepted, &dlg, [&] {
    pipeline::Experiment e = base;
    e.sweep.pressures.clear();
    e.sweep.pressureFrom = from->value();
    e.sweep.pressureTo = to->value();
    e.sweep.pressureCount = count->value();
    e.sweep.samples = samples->value();
    e.outputs.bootstrapReplicas = boots->value();
    if (dirEdit->text().trimmed().isEmpty()) {
      err->setText(tr("Choose an output folder."));
      return;
    }
    QString why;
    if (!startSweep(e, dirEdit->text().trimmed(), jobs->value(), &why)) {
      err->setText(tr("Refused: %1").arg(why));
      return;
    }
    settings_->setValue("sweep/dir", dirEdit->text().trimmed());
    emit startedFromDialog();
    dlg.accept();
  });
  dlg.exec();
}

}  // namespace elaston::window
