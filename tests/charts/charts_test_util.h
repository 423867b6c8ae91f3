// Helpers of the chart tests: looking at rendered pixels.
#pragma once

#include <QColor>
#include <QImage>
#include <QRect>
#include <QString>
#include <algorithm>
#include <cstdlib>
#include <ostream>
#include <set>

/// Readable QString values in GoogleTest failure messages.
inline void PrintTo(const QString& s, std::ostream* os) {
  *os << '"' << s.toStdString() << '"';
}

namespace charts_test {

/// Pixels within `tolerance` (per channel) of `c`.
inline bool near(QRgb p, const QColor& c, int tolerance = 40) {
  return std::abs(qRed(p) - c.red()) <= tolerance && std::abs(qGreen(p) - c.green()) <= tolerance &&
         std::abs(qBlue(p) - c.blue()) <= tolerance;
}

/// A pixel of colour `c` blended over white with coverage >= minCoverage (antialiased thin lines are mostly
/// such blends): every channel fits p = 255 (1 - a) + c a with one a, within 0.12.
inline bool tinted(QRgb p, const QColor& c, double minCoverage = 0.4) {
  double lo = 0.0, hi = 1.0;
  const int pc[3] = {qRed(p), qGreen(p), qBlue(p)};
  const int cc[3] = {c.red(), c.green(), c.blue()};
  for (int k = 0; k < 3; ++k) {
    if (cc[k] > 200) {
      if (std::abs(pc[k] - cc[k]) > 50) return false;  // a channel the colour keeps high stays high
      continue;
    }
    const double a = (255.0 - pc[k]) / (255.0 - cc[k]);
    lo = std::max(lo, a - 0.12);
    hi = std::min(hi, a + 0.12);
  }
  return lo <= hi && hi >= minCoverage;
}

/// Pixels of colour c (exact within `tolerance` per channel) in a region (the whole image by default).
inline int countNear(const QImage& im, const QColor& c, QRect region = {}, int tolerance = 40) {
  if (region.isNull()) region = im.rect();
  region = region.intersected(im.rect());
  int n = 0;
  for (int y = region.top(); y <= region.bottom(); ++y) {
    for (int x = region.left(); x <= region.right(); ++x) n += near(im.pixel(x, y), c, tolerance) ? 1 : 0;
  }
  return n;
}

/// Pixels of colour c, blended over white with coverage >= 0.4, in a region.
inline int countTinted(const QImage& im, const QColor& c, QRect region = {}) {
  if (region.isNull()) region = im.rect();
  region = region.intersected(im.rect());
  int n = 0;
  for (int y = region.top(); y <= region.bottom(); ++y) {
    for (int x = region.left(); x <= region.right(); ++x) n += tinted(im.pixel(x, y), c) ? 1 : 0;
  }
  return n;
}

inline int distinctColours(const QImage& im) {
  std::set<QRgb> colours;
  for (int y = 0; y < im.height(); ++y) {
    for (int x = 0; x < im.width(); ++x) colours.insert(im.pixel(x, y) & 0xFFFFFFu);
  }
  return static_cast<int>(colours.size());
}

/// The plot frame: the outermost rows and columns more than half covered by dark pixels (only the frame
/// of the plot area is that long; tick marks, labels and text are short). Null if there is none.
inline QRect findFrame(const QImage& im) {
  auto dark = [&](int x, int y) {
    const QRgb p = im.pixel(x, y);
    return qRed(p) < 128 && qGreen(p) < 128 && qBlue(p) < 128;
  };
  int top = -1, bottom = -1, left = -1, right = -1;
  for (int y = 0; y < im.height(); ++y) {
    int n = 0;
    for (int x = 0; x < im.width(); ++x) n += dark(x, y) ? 1 : 0;
    if (n > im.width() / 2) {
      if (top < 0) top = y;
      bottom = y;
    }
  }
  for (int x = 0; x < im.width(); ++x) {
    int n = 0;
    for (int y = 0; y < im.height(); ++y) n += dark(x, y) ? 1 : 0;
    if (n > im.height() / 2) {
      if (left < 0) left = x;
      right = x;
    }
  }
  if (top < 0 || left < 0 || bottom <= top || right <= left) return {};
  return QRect(QPoint(left, top), QPoint(right, bottom));
}

/// Pixel of fractional plot position (fx, fy) (0..1 from the bottom left) inside a frame.
inline QPoint at(const QRect& frame, double fx, double fy) {
  return QPoint(static_cast<int>(frame.left() + fx * frame.width() + 0.5),
                static_cast<int>(frame.bottom() - fy * frame.height() + 0.5));
}

/// A square of half width r around p.
inline QRect around(QPoint p, int r) {
  return QRect(p.x() - r, p.y() - r, 2 * r + 1, 2 * r + 1);
}

}  // namespace charts_test
