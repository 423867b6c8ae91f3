// Holding back the repaints of some widgets while a batch of changes is applied (the fits panel's charts
// and tables, the status line). GUI thread only.
#pragma once

#include <QCoreApplication>
#include <QEvent>
#include <QWidget>
#include <initializer_list>
#include <vector>

namespace elaston::window {

// Holds back the repaints of some widgets while a batch of changes is applied, then lets them repaint
// once, in the same pass of the event loop. Without it a fit result repainted the window four times
// (each chart's scene settles in two queued calls, and QProgressBar::setValue repaints at once), and
// with a QOpenGLWidget in the window every repaint composes the whole window: 10-15 ms each on
// llvmpipe, back to back. The scenes' queued calls and the pending layout requests are delivered
// before the repaints are let go, so what is painted is the settled chart.
class HeldRepaints {
 public:
  HeldRepaints(std::initializer_list<QWidget*> widgets, std::initializer_list<QObject*> scenes)
      : widgets_(widgets), scenes_(scenes) {
    for (QWidget*& w : widgets_) {
      if (w->updatesEnabled()) {
        w->setUpdatesEnabled(false);
      } else {
        w = nullptr;  // held by someone else: theirs to release
      }
    }
  }
  ~HeldRepaints() {
    if (!scenes_.empty()) QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
    for (QObject* s : scenes_) QCoreApplication::sendPostedEvents(s, QEvent::MetaCall);
    for (QWidget* w : widgets_)
      if (w) w->setUpdatesEnabled(true);
  }
  HeldRepaints(const HeldRepaints&) = delete;
  HeldRepaints& operator=(const HeldRepaints&) = delete;

 private:
  std::vector<QWidget*> widgets_;
  std::vector<QObject*> scenes_;
};

}  // namespace elaston::window
