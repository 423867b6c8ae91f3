// The pipeline's FigureRenderer (pipeline/figure_spec.h) on QtCharts: PNG and SVG of a FigureSpec.
#pragma once

#include <QByteArray>
#include <QImage>
#include <string>

#include "pipeline/figure_spec.h"

namespace elaston::charts {

class FigureChart;

/// Draws a FigureSpec through FigureChart (charts/figure_chart.h) at exactly spec.width x spec.height pixels
/// and writes a PNG (that size) and an SVG (QSvgGenerator: the same size and viewBox, resolution 96 dpi, the
/// CSS pixel, so browsers and Inkscape show it at the PNG's size; fonts are pixel-sized, so no resolution
/// shrinks the text).
///
/// Files: each is written to a temporary name in its own directory and renamed over the target
/// (QSaveFile), and both are rendered and opened before either is renamed, so a failure to render or to
/// open leaves both older files untouched. Any failure throws std::runtime_error naming the path (bad
/// spec, bad size, no writable directory, a write or rename that fails); the temporaries are removed.
/// An empty path skips that file (at least one must be given).
///
/// Threading and platform: QtCharts is QWidget-based. Call write() from the GUI thread of a process with a
/// QApplication (not QGuiApplication); it works with QT_QPA_PLATFORM=offscreen and no X server. Called from
/// another thread or without a QApplication it throws (it never touches widgets off the GUI thread). It
/// does not spin the event loop: the chart is laid out synchronously in an invisible view.
class QtChartsFigureRenderer : public pipeline::FigureRenderer {
 public:
  void write(const pipeline::FigureSpec& spec, const std::string& pngPath,
             const std::string& svgPath) override;

  /// The PNG image and the SVG document of a spec, in memory (same rules, same checks, no files);
  /// `what` names the figure in error messages.
  struct Rendered {
    QImage image;
    QByteArray png;
    QByteArray svg;
  };
  static Rendered render(const pipeline::FigureSpec& spec, bool png, bool svg, const std::string& what);
};

/// Writes every (path, bytes) pair atomically as described above: all are opened (temporaries) and
/// written before any is renamed. Throws std::runtime_error naming the failing path.
void writeFilesAtomically(const std::vector<std::pair<std::string, QByteArray>>& files);

}  // namespace elaston::charts
