// QtChartsFigureRenderer: exact sizes, series drawn where the data say, log axes with points <= 0,
// SVG output, atomic writes and errors that name the path.
#include <gtest/gtest.h>
#include <sched.h>
#include <sys/mount.h>
#include <unistd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QPainter>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "charts/figure_chart.h"
#include "charts/qtcharts_figure_renderer.h"
#include "charts_test_util.h"

using namespace elaston;
using charts_test::around;
using charts_test::at;
using charts_test::countNear;
using charts_test::countTinted;
using Style = pipeline::FigureSeries::Style;

namespace {

const QColor kMagenta(0xFF, 0x00, 0xFF);
const QColor kGreen(0x00, 0xC0, 0x00);

/// Output directory: ELASTON_CHARTS_TEST_OUT if set (kept, to look at), else a temporary one.
struct OutDir {
  QTemporaryDir tmp;
  QString dir;
  OutDir() {
    const QByteArray keep = qgetenv("ELASTON_CHARTS_TEST_OUT");
    if (!keep.isEmpty()) {
      dir = QString::fromLocal8Bit(keep);
      QDir().mkpath(dir);
    } else {
      dir = tmp.path();
    }
  }
  std::string file(const QString& name) const { return (dir + u'/' + name).toStdString(); }
};

/// y = x as a magenta line and one green point at (0.25, 0.75), on [0, 1] x [0, 1].
pipeline::FigureSpec diagonalSpec(int w, int h) {
  pipeline::FigureSpec spec;
  spec.title = "Diagonal";
  spec.xLabel = "x";
  spec.yLabel = "y";
  spec.width = w;
  spec.height = h;
  spec.xMin = 0.0;
  spec.xMax = 1.0;
  spec.yMin = 0.0;
  spec.yMax = 1.0;
  pipeline::FigureSeries line{"y = x", Style::Line, {}, {}, {}, "#ff00ff"};
  for (int i = 0; i <= 50; ++i) {
    line.x.push_back(i / 50.0);
    line.y.push_back(i / 50.0);
  }
  pipeline::FigureSeries point{"point", Style::Points, {0.25}, {0.75}, {0.05}, "#00c000"};
  spec.series = {line, point};
  return spec;
}

std::string readAll(const std::string& path) {
  QFile f(QString::fromStdString(path));
  if (!f.open(QIODevice::ReadOnly)) return "<unreadable>";
  return f.readAll().toStdString();
}

void writeText(const std::string& path, const std::string& text) {
  QFile f(QString::fromStdString(path));
  ASSERT_TRUE(f.open(QIODevice::WriteOnly));
  f.write(text.c_str(), static_cast<qint64>(text.size()));
}

QStringList entries(const QString& dir) {
  return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::System);
}

}  // namespace

TEST(FigureRenderer, PngHasTheExactSizeAndManyColours) {
  OutDir out;
  charts::QtChartsFigureRenderer r;
  for (auto [w, h] : {std::pair{800, 600}, std::pair{333, 222}, std::pair{1200, 900}}) {
    const std::string png = out.file(QStringLiteral("size_%1x%2.png").arg(w).arg(h));
    r.write(diagonalSpec(w, h), png, out.file(QStringLiteral("size_%1x%2.svg").arg(w).arg(h)));
    const QImage im(QString::fromStdString(png));
    ASSERT_FALSE(im.isNull()) << png;
    EXPECT_EQ(im.width(), w);
    EXPECT_EQ(im.height(), h);
    // Text, antialiased lines and markers: far more than a handful of colours.
    EXPECT_GT(charts_test::distinctColours(im), 50) << png;
  }
}

TEST(FigureRenderer, SeriesPixelsAreWhereTheDataSay) {
  OutDir out;
  const std::string png = out.file("diagonal.png");
  charts::QtChartsFigureRenderer().write(diagonalSpec(800, 600), png, "");
  const QImage im(QString::fromStdString(png));
  const QRect frame = charts_test::findFrame(im);
  ASSERT_FALSE(frame.isNull()) << "no plot frame found";
  // The plot area takes most of the figure.
  EXPECT_GT(frame.width(), 800 / 2);
  EXPECT_GT(frame.height(), 600 / 2);
  // The line y = x passes through every (t, t) and nowhere near (0.8, 0.2) or (0.2, 0.8) where the plot is
  // empty, and the legend is elsewhere.
  for (double t : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    EXPECT_GT(countNear(im, kMagenta, around(at(frame, t, t), 3)), 0) << "line missing at t = " << t;
  }
  EXPECT_EQ(countNear(im, kMagenta, around(at(frame, 0.75, 0.25), 20)), 0);
  // The green marker sits at (0.25, 0.75), with its error bar of +-0.05 above and below.
  EXPECT_GT(countNear(im, kGreen, around(at(frame, 0.25, 0.75), 3)), 4);
  EXPECT_GT(countTinted(im, kGreen, around(at(frame, 0.25, 0.79), 2)), 0) << "upper error bar";
  EXPECT_GT(countTinted(im, kGreen, around(at(frame, 0.25, 0.71), 2)), 0) << "lower error bar";
  EXPECT_EQ(countTinted(im, kGreen, around(at(frame, 0.25, 0.65), 3)), 0) << "bar too long";
  EXPECT_EQ(countTinted(im, kGreen, around(at(frame, 0.25, 0.85), 3)), 0) << "bar too long";
}

TEST(FigureRenderer, LogAxisSeriesWithAZeroIsStillDrawn) {
  OutDir out;
  pipeline::FigureSpec spec;
  spec.xLabel = "x";
  spec.yLabel = "P";
  spec.yScale = pipeline::AxisScale::Log;
  spec.xMin = 0.0;
  spec.xMax = 5.0;
  spec.yMin = 0.1;
  spec.yMax = 1000.0;
  // y = 0 at x = 2 (an empty bin) and a NaN at x = 4.5: both left out, the others drawn.
  spec.series = {{"", Style::Points, {1, 2, 3, 4, 4.5}, {1, 0, 10, 100, NAN}, {}, "#00c000"}};
  const std::string png = out.file("log_zero.png");
  charts::QtChartsFigureRenderer().write(spec, png, out.file("log_zero.svg"));
  const QImage im(QString::fromStdString(png));
  const QRect frame = charts_test::findFrame(im);
  ASSERT_FALSE(frame.isNull());
  auto fy = [](double y) { return (std::log10(y) + 1.0) / 4.0; };  // decades -1 .. 3
  for (auto [x, y] : {std::pair{1.0, 1.0}, std::pair{3.0, 10.0}, std::pair{4.0, 100.0}}) {
    EXPECT_GT(countNear(im, kGreen, around(at(frame, x / 5.0, fy(y)), 3)), 4)
        << "point (" << x << ", " << y << ")";
  }
  // Nothing at x = 2 anywhere in the plot's column (never drawn at 0 or at the bottom edge).
  const QPoint col = at(frame, 2.0 / 5.0, 0.5);
  EXPECT_EQ(countNear(im, kGreen, QRect(col.x() - 4, frame.top(), 9, frame.height())), 0);

  // The same data on a FigureChart: three points kept, the raw data untouched.
  charts::FigureChart chart;
  chart.setSpec(spec);
  EXPECT_EQ(chart.xySeries(0)->count(), 3);
  EXPECT_EQ(chart.figureSpec().series[0].y.size(), 5u);
}

TEST(FigureRenderer, SvgParsesWithTheSizeAndViewBox) {
  OutDir out;
  pipeline::FigureSpec spec = diagonalSpec(640, 480);
  spec.xLabel = "E/<E>";      // must be escaped, not taken for markup
  spec.title = "<E> & beta";  // the title as well: it is also the SVG's <title> element
  const std::string svg = out.file("diagonal.svg");
  charts::QtChartsFigureRenderer().write(spec, out.file("diagonal_640.png"), svg);
  QSvgRenderer renderer(QString::fromStdString(svg));
  ASSERT_TRUE(renderer.isValid());
  EXPECT_EQ(renderer.viewBox(), QRect(0, 0, 640, 480));
  // width and height in mm at 96 dpi (the CSS pixel): 640 x 480 px in a browser or Inkscape.
  const std::string text = readAll(svg);
  const QRegularExpression size(QStringLiteral("<svg width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\""));
  const auto m = size.match(QString::fromStdString(text));
  ASSERT_TRUE(m.hasMatch());
  EXPECT_NEAR(m.captured(1).toDouble() / 25.4 * 96.0, 640.0, 0.5);
  EXPECT_NEAR(m.captured(2).toDouble() / 25.4 * 96.0, 480.0, 0.5);
  EXPECT_NE(text.find("E/&lt;E&gt;"), std::string::npos);
  EXPECT_NE(text.find("<title>&lt;E&gt; &amp; beta</title>"), std::string::npos);
  EXPECT_NE(text.find("sans-serif"), std::string::npos) << "generic font family missing";
  // Rendering the SVG back gives the magenta line where the PNG has it.
  QImage back(640, 480, QImage::Format_ARGB32);
  back.fill(Qt::white);
  {
    QPainter p(&back);
    renderer.render(&p);
  }
  back.save(QString::fromStdString(out.file("diagonal_svg_back.png")));
  const QRect frame = charts_test::findFrame(back);
  ASSERT_FALSE(frame.isNull());
  EXPECT_GT(countTinted(back, kMagenta, around(at(frame, 0.5, 0.5), 3)), 0);
  EXPECT_GT(countTinted(back, kMagenta, around(at(frame, 0.8, 0.8), 3)), 0);
  EXPECT_EQ(countTinted(back, kMagenta, around(at(frame, 0.8, 0.2), 10)), 0);
}

TEST(FigureRenderer, UnwritablePathThrowsNamingItAndKeepsTheOlderFile) {
  QTemporaryDir dir;
  const std::string png = (dir.path() + "/figure.png").toStdString();
  writeText(png, "older figure");
  const std::string badSvg = "/nonexistent-elaston-dir/figure.svg";
  try {
    charts::QtChartsFigureRenderer().write(diagonalSpec(400, 300), png, badSvg);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(badSvg), std::string::npos) << e.what();
  }
  // Both files are opened before either is renamed: the good one is not replaced either, and no
  // temporary is left behind.
  EXPECT_EQ(readAll(png), "older figure");
  EXPECT_EQ(entries(dir.path()), QStringList{"figure.png"});

  // A PNG path in a missing directory.
  const std::string badPng = "/nonexistent-elaston-dir/figure.png";
  try {
    charts::QtChartsFigureRenderer().write(diagonalSpec(400, 300), badPng, "");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(badPng), std::string::npos) << e.what();
  }

  // The target is a directory: it cannot be replaced and stays.
  const QString sub = dir.path() + "/sub.png";
  ASSERT_TRUE(QDir().mkdir(sub));
  writeText((sub + "/inside").toStdString(), "x");
  EXPECT_THROW(charts::QtChartsFigureRenderer().write(diagonalSpec(400, 300), sub.toStdString(), ""),
               std::runtime_error);
  EXPECT_TRUE(QFileInfo(sub).isDir());
  EXPECT_EQ(readAll((sub + "/inside").toStdString()), "x");
  EXPECT_EQ(entries(dir.path()), QStringList{"figure.png"});
}

// Makes `dir` unwritable for this process. Root ignores directory permissions, so as root (CI runs as root)
// the directory becomes a read-only bind mount in a mount namespace of this process's own (each test runs
// in a process of its own under CTest; nothing outside the process sees the mount). Returns what failed.
static std::string makeUnwritable(const QString& dir) {
  if (geteuid() != 0)
    return QFile::setPermissions(dir, QFile::ReadOwner | QFile::ExeOwner) ? "" : "chmod failed";
  const std::string d = dir.toStdString();
  if (::unshare(CLONE_NEWNS) != 0) return std::string("unshare(CLONE_NEWNS): ") + std::strerror(errno);
  if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
    return std::string("mount private: ") + std::strerror(errno);
  if (::mount(d.c_str(), d.c_str(), nullptr, MS_BIND, nullptr) != 0)
    return std::string("bind mount: ") + std::strerror(errno);
  if (::mount(nullptr, d.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr) != 0)
    return std::string("remount read-only: ") + std::strerror(errno);
  return {};
}

TEST(FigureRenderer, ReadOnlyDirectoryKeepsTheOlderFile) {
  QTemporaryDir dir;
  const std::string png = (dir.path() + "/figure.png").toStdString();
  writeText(png, "older figure");
  const std::string failed = makeUnwritable(dir.path());
  ASSERT_EQ(failed, "") << "the directory could not be made unwritable";
  // The directory is unwritable indeed (a write that succeeded would prove nothing).
  ASSERT_FALSE(QFile(dir.path() + "/probe").open(QIODevice::WriteOnly));
  try {
    charts::QtChartsFigureRenderer().write(diagonalSpec(400, 300), png, "");
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(png), std::string::npos) << e.what();
  }
  if (geteuid() == 0) ::umount2(dir.path().toStdString().c_str(), MNT_DETACH);
  QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
  EXPECT_EQ(readAll(png), "older figure");
  EXPECT_EQ(entries(dir.path()), QStringList{"figure.png"});
}

TEST(FigureRenderer, BadSpecThrowsNamingThePathAndWritesNothing) {
  QTemporaryDir dir;
  const std::string png = (dir.path() + "/bad.png").toStdString();
  pipeline::FigureSpec spec = diagonalSpec(400, 300);
  spec.series[1].yError = {0.1, 0.2};  // two errors for one point
  try {
    charts::QtChartsFigureRenderer().write(spec, png, "");
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(png), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("yError"), std::string::npos) << e.what();
  }
  spec = diagonalSpec(0, 300);
  EXPECT_THROW(charts::QtChartsFigureRenderer().write(spec, png, ""), std::runtime_error);
  spec = diagonalSpec(400, 300);
  spec.series[0].color = "not-a-colour";
  EXPECT_THROW(charts::QtChartsFigureRenderer().write(spec, png, ""), std::runtime_error);
  EXPECT_THROW(charts::QtChartsFigureRenderer().write(diagonalSpec(400, 300), "", ""), std::runtime_error);
  EXPECT_TRUE(entries(dir.path()).isEmpty());
}

TEST(FigureRenderer, RefusesToDrawOffTheGuiThread) {
  QTemporaryDir dir;
  const std::string png = (dir.path() + "/thread.png").toStdString();
  std::string message;
  std::thread t([&] {
    try {
      charts::QtChartsFigureRenderer().write(diagonalSpec(400, 300), png, "");
    } catch (const std::runtime_error& e) {
      message = e.what();
    }
  });
  t.join();
  EXPECT_NE(message.find("GUI thread"), std::string::npos) << message;
  EXPECT_FALSE(QFileInfo::exists(QString::fromStdString(png)));
}

TEST(FigureRenderer, ExponentLabelsAreTypesetWithSuperscripts) {
  OutDir out;
  pipeline::FigureSpec spec;
  spec.xLabel = "E";
  spec.yLabel = "P(E)";
  spec.xScale = pipeline::AxisScale::Log;
  spec.yScale = pipeline::AxisScale::Log;
  pipeline::FigureSeries s;
  s.name = "contacts";
  for (int i = 0; i <= 40; ++i) {
    s.x.push_back(1e-8 * std::pow(10.0, 0.1 * i));  // 1e-8 .. 1e-4
    s.y.push_back(1e6 * std::exp(-s.x.back() / 1e-5));
  }
  spec.series = {s};
  const std::string svg = out.file("exponents.svg");
  charts::QtChartsFigureRenderer().write(spec, out.file("exponents.png"), svg);
  const std::string text = readAll(svg);
  // 10 and a superscript −6 (U+2212), never the printf form.
  EXPECT_EQ(text.find(">1e-06<"), std::string::npos);
  EXPECT_EQ(text.find("1e-0"), std::string::npos);
  EXPECT_NE(text.find(">10</text>"), std::string::npos);
  EXPECT_NE(text.find(">−6</text>"), std::string::npos);
  EXPECT_NE(text.find(">−8</text>"), std::string::npos);
}

TEST(FigureRenderer, AnAxisOfManyDecadesLabelsEveryFewDecadesAndElidesNone) {
  // Energies from 1e-13 to 10 (the paper study at p = 1 and 100 on one figure): one label per decade
  // left QtCharts too little room per label, and it drew "1e+00" and "1e+01" as "1e...".
  OutDir out;
  pipeline::FigureSpec spec;
  spec.xLabel = "E";
  spec.yLabel = "P(E)";
  spec.width = 1000;
  spec.height = 700;
  spec.xScale = pipeline::AxisScale::Log;
  spec.yScale = pipeline::AxisScale::Log;
  pipeline::FigureSeries s;
  s.name = "contacts";
  for (int i = 0; i <= 140; ++i) {
    s.x.push_back(1e-13 * std::pow(10.0, 0.1 * i));  // 1e-13 .. 10
    s.y.push_back(1e9 * std::pow(10.0, -0.09 * i));  // 1e9 .. ~1e-4
  }
  spec.series = {s};
  const std::string svg = out.file("decades.svg");
  charts::QtChartsFigureRenderer().write(spec, out.file("decades.png"), svg);
  const std::string text = readAll(svg);
  EXPECT_EQ(text.find("..."), std::string::npos) << "an elided label";
  EXPECT_EQ(text.find("\u2026"), std::string::npos) << "an elided label";
  EXPECT_EQ(text.find(">1e"), std::string::npos) << "a label left in printf form";
  // Every other decade on both axes: 10^-12 ... 10^0 on x, 10^-4 ... 10^8 on y, in superscripts.
  for (const char* e : {">−12</text>", ">−6</text>", ">0</text>", ">8</text>"})
    EXPECT_NE(text.find(e), std::string::npos) << e;
  for (const char* e : {">−11</text>", ">−3</text>", ">7</text>"})
    EXPECT_EQ(text.find(e), std::string::npos) << e << " (an odd decade: one label per decade)";
}
