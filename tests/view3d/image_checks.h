// Pixel statistics the render tests judge images by.
#pragma once

#include <QColor>
#include <QImage>
#include <QRectF>
#include <QSet>
#include <QString>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>

namespace view3d_test {

struct ImageStats {
  int distinctColors = 0;  ///< distinct colours at 5 bits a channel
  double saturated = 0;    ///< fraction of pixels with max - min channel > 60 (chains; never the background)
  double nonBackground = 0;  ///< fraction of pixels far from the background gradient (not greyish-dark)
};

inline ImageStats imageStats(const QImage& in) {
  const QImage img = in.convertToFormat(QImage::Format_RGB32);
  QSet<int> colors;
  long sat = 0, fg = 0;
  const long n = static_cast<long>(img.width()) * img.height();
  for (int y = 0; y < img.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < img.width(); ++x) {
      const int r = qRed(line[x]), g = qGreen(line[x]), b = qBlue(line[x]);
      colors.insert(((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3));
      const int mx = std::max({r, g, b}), mn = std::min({r, g, b});
      if (mx - mn > 60) ++sat;
      // The background runs from (14, 15, 20) to (51, 56, 69): dark and bluish grey.
      if (mx > 90 || mx - mn > 40) ++fg;
    }
  }
  ImageStats s;
  s.distinctColors = static_cast<int>(colors.size());
  s.saturated = n ? double(sat) / double(n) : 0;
  s.nonBackground = n ? double(fg) / double(n) : 0;
  return s;
}

/// Pixels within `tol` (Euclidean, 0..255 units) of the colour, inside the rectangle given in
/// normalised viewport coordinates (x0, y0, x1, y1 with y up, as VTK's).
inline int countNear(const QImage& in, const std::array<double, 3>& rgb01,
                     const std::array<double, 4>& region, double tol = 28) {
  const QImage img = in.convertToFormat(QImage::Format_RGB32);
  const int x0 = static_cast<int>(region[0] * img.width()), x1 = static_cast<int>(region[2] * img.width());
  const int y0 = static_cast<int>((1 - region[3]) * img.height()),
            y1 = static_cast<int>((1 - region[1]) * img.height());
  int count = 0;
  for (int y = std::max(0, y0); y < std::min(img.height(), y1); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = std::max(0, x0); x < std::min(img.width(), x1); ++x) {
      const double dr = qRed(line[x]) - 255 * rgb01[0], dg = qGreen(line[x]) - 255 * rgb01[1],
                   db = qBlue(line[x]) - 255 * rgb01[2];
      if (std::sqrt(dr * dr + dg * dg + db * db) < tol) ++count;
    }
  }
  return count;
}

/// Bounding box, in pixels, of what is drawn bright (spheres, chains, the box's edges: a channel above
/// 150), the colour bar (right 15%) left out. Empty when nothing is.
inline QRectF brightExtent(const QImage& in) {
  const QImage img = in.convertToFormat(QImage::Format_RGB32);
  int y0 = img.height(), y1 = -1, x0 = img.width(), x1 = -1;
  for (int y = 0; y < img.height(); ++y) {
    const auto* line = reinterpret_cast<const QRgb*>(img.constScanLine(y));
    for (int x = 0; x < static_cast<int>(0.85 * img.width()); ++x)
      if (std::max({qRed(line[x]), qGreen(line[x]), qBlue(line[x])}) > 150) {
        y0 = std::min(y0, y), y1 = std::max(y1, y), x0 = std::min(x0, x), x1 = std::max(x1, x);
      }
  }
  return y1 < 0 ? QRectF() : QRectF(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
}

/// With ELASTON_VIEW3D_KEEP_IMAGES=<folder> set, the tests leave their images there for a person to
/// look at (the statistics judge that something is drawn; only eyes judge that it reads well).
inline void keepImage(const QImage& img, const char* name) {
  const char* dir = std::getenv("ELASTON_VIEW3D_KEEP_IMAGES");
  if (dir && *dir) img.save(QString::fromUtf8(dir) + "/" + QString::fromUtf8(name) + ".png");
}

}  // namespace view3d_test
