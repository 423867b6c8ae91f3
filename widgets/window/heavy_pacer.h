// The spacing of the two heavy things the GUI thread does while a sample runs: a new picture in the 3D
// view and new fits on the charts. They are kept kBreathMs apart, so that input and timers are served
// between them (no GUI frame over 100 ms), and fits wait for the picture being drawn to be on screen.
// Shared by the view panel (pictures) and the fits panel (fits). GUI thread only.
#pragma once

#include <QElapsedTimer>
#include <algorithm>

namespace elaston::window {

class HeavyPacer {
 public:
  static constexpr qint64 kBreathMs = 25;

  HeavyPacer() {
    heavy_.start();
    render_.start();
  }
  /// ms since a picture or fits last went on screen.
  qint64 sinceHeavy() const { return heavy_.elapsed(); }
  /// A picture or fits went on screen.
  void heavyDone() { heavy_.restart(); }
  /// A picture was asked of the view.
  void renderStarted() {
    render_.restart();
    rendering_ = true;
  }
  /// The picture asked for is on screen; returns the ms it took. heavyDone() follows.
  qint64 renderFinished() {
    rendering_ = false;
    const qint64 cost = render_.elapsed();
    heavy_.restart();
    return cost;
  }
  bool rendering() const { return rendering_; }
  /// ms until new fits may go on the charts: kBreathMs after the last heavy update, and after the
  /// picture being drawn is on screen, or at the latest 300 ms after it was asked for (a hidden view
  /// never swaps).
  qint64 fitsWait() const {
    qint64 wait = kBreathMs - heavy_.elapsed();
    if (rendering_) wait = std::max(wait, 300 - render_.elapsed());
    return std::max<qint64>(0, wait);
  }

 private:
  QElapsedTimer heavy_, render_;
  bool rendering_ = false;
};

}  // namespace elaston::window
