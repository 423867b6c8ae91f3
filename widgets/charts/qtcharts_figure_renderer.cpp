#include "charts/qtcharts_figure_renderer.h"

#include <QApplication>
#include <QBuffer>
#include <QChartView>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QPainter>
#include <QRegularExpression>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QThread>
#include <memory>
#include <stdexcept>
#include <vector>

#include "charts/figure_chart.h"

namespace elaston::charts {

namespace {

constexpr int kMaxPixels = 16384;

[[noreturn]] void fail(const std::string& what, const std::string& why) {
  throw std::runtime_error("figure " + what + ": " + why);
}

void paintScene(QChartView& view, QPainter& painter, int width, int height) {
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.setRenderHint(QPainter::TextAntialiasing, true);
  painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
  view.scene()->render(&painter, QRectF(0, 0, width, height), view.chart()->geometry(),
                       Qt::IgnoreAspectRatio);
}

}  // namespace

QtChartsFigureRenderer::Rendered QtChartsFigureRenderer::render(const pipeline::FigureSpec& spec, bool png,
                                                                bool svg, const std::string& what) {
  QCoreApplication* app = QCoreApplication::instance();
  if (!qobject_cast<QApplication*>(app)) {
    fail(what,
         "no QApplication in this process (QtCharts needs one; QT_QPA_PLATFORM=offscreen works headless)");
  }
  if (QThread::currentThread() != app->thread()) fail(what, "must be drawn from the GUI thread");
  if (spec.width < 1 || spec.height < 1 || spec.width > kMaxPixels || spec.height > kMaxPixels) {
    fail(what, "size " + std::to_string(spec.width) + " x " + std::to_string(spec.height) +
                   " is not within 1.." + std::to_string(kMaxPixels));
  }
  const int w = spec.width, h = spec.height;

  auto* chart = new FigureChart;
  chart->setMetricsScale(metricsScaleFor(w, h));
  try {
    chart->setSpec(spec);
  } catch (const std::exception& e) {
    delete chart;
    fail(what, e.what());
  }
  QChartView view(chart);  // owns the chart
  view.setAttribute(Qt::WA_DontShowOnScreen, true);
  view.setFrameShape(QFrame::NoFrame);
  view.setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  view.setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  view.setRenderHint(QPainter::Antialiasing, true);
  view.resize(w, h);
  chart->resize(QSizeF(w, h));
  // Never shown (no window, not even an offscreen one): the chart's layout (title, axes, plot area) is
  // activated synchronously instead, then the items that follow it. Gives the same pixels as a view that
  // was shown and ran its events, without spinning the caller's event loop.
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  if (chart->layout()) chart->layout()->activate();
  QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
  chart->updateLegendPlacement();
  chart->typesetExponentLabels();

  Rendered out;
  if (png) {
    out.image = QImage(w, h, QImage::Format_ARGB32_Premultiplied);
    out.image.fill(Qt::white);
    {
      QPainter painter(&out.image);
      paintScene(view, painter, w, h);
    }
    QBuffer buffer(&out.png);
    buffer.open(QIODevice::WriteOnly);
    if (!out.image.save(&buffer, "PNG")) fail(what, "PNG encoding failed");
  }
  if (svg) {
    QBuffer buffer(&out.svg);
    buffer.open(QIODevice::WriteOnly);
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(QSize(w, h));
    generator.setViewBox(QRect(0, 0, w, h));
    generator.setResolution(96);  // the CSS pixel: browsers and Inkscape show it at width x height px
    // QSvgGenerator writes the title into <title> as it is: "<E>" or "&" would make the file unreadable.
    generator.setTitle(QString::fromStdString(spec.title).toHtmlEscaped());
    generator.setDescription(QStringLiteral("Elaston Workbench figure"));
    QPainter painter;
    if (!painter.begin(&generator)) fail(what, "cannot start the SVG generator");
    paintScene(view, painter, w, h);
    if (!painter.end() || out.svg.isEmpty()) fail(what, "SVG generation failed");
    // QSvgGenerator names the font family alone; a viewer without it would fall back to its default
    // (often a serif font). Add the generic family.
    QString text = QString::fromUtf8(out.svg);
    static const QRegularExpression family(QStringLiteral("font-family=\"([^\",]+)\""));
    text.replace(family, QStringLiteral("font-family=\"\\1, sans-serif\""));
    out.svg = text.toUtf8();
  }
  return out;
}

void writeFilesAtomically(const std::vector<std::pair<std::string, QByteArray>>& files) {
  std::vector<std::unique_ptr<QSaveFile>> open;
  for (const auto& [path, bytes] : files) {
    auto f = std::make_unique<QSaveFile>(QString::fromStdString(path));
    f->setDirectWriteFallback(false);  // never write the target in place
    if (!f->open(QIODevice::WriteOnly))
      fail(path, "cannot open for writing: " + f->errorString().toStdString());
    if (f->write(bytes) != bytes.size()) fail(path, "write failed: " + f->errorString().toStdString());
    open.push_back(std::move(f));
  }
  // Everything is on disk under temporary names: rename each over its target.
  for (std::size_t i = 0; i < open.size(); ++i) {
    if (!open[i]->commit()) {
      fail(files[i].first, "cannot replace the file: " + open[i]->errorString().toStdString());
    }
  }
}

void QtChartsFigureRenderer::write(const pipeline::FigureSpec& spec, const std::string& pngPath,
                                   const std::string& svgPath) {
  if (pngPath.empty() && svgPath.empty()) fail("(no path)", "neither a PNG nor an SVG path was given");
  const std::string what = pngPath.empty() ? svgPath : svgPath.empty() ? pngPath : pngPath + " / " + svgPath;
  Rendered r = render(spec, !pngPath.empty(), !svgPath.empty(), what);
  std::vector<std::pair<std::string, QByteArray>> files;
  if (!pngPath.empty()) files.emplace_back(pngPath, std::move(r.png));
  if (!svgPath.empty()) files.emplace_back(svgPath, std::move(r.svg));
  writeFilesAtomically(files);
}

}  // namespace elaston::charts
