// A figure as plain data: what the pipeline wants drawn. The pipeline builds these (it knows the
// physics and the fits); a FigureRenderer (widgets/charts, QtCharts) draws them. Keeping the spec here
// keeps the pipeline free of widgets, and the same data go to histograms/*.csv beside every figure.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace elaston::pipeline {

enum class AxisScale { Linear, Log };

struct FigureSeries {
  enum class Style { Points, Line };
  std::string name;  ///< legend entry
  Style style = Style::Points;
  std::vector<double> x, y;
  std::vector<double> yError;  ///< optional (same size as y): drawn as vertical error bars on Points
  std::string color;           ///< "#rrggbb"; empty: the renderer's palette in series order
};

struct FigureSpec {
  std::string title, xLabel, yLabel;
  AxisScale xScale = AxisScale::Linear, yScale = AxisScale::Linear;
  std::vector<FigureSeries> series;
  int width = 800, height = 600;                 ///< pixels of the PNG; the SVG has the same size and viewBox
  std::optional<double> xMin, xMax, yMin, yMax;  ///< axis ranges; unset: fitted to the data
};

/// Draws figures. Implementations write atomically (a temporary name, then rename) and throw
/// std::runtime_error naming the path on any failure, leaving an older file of that name intact.
/// Points with a coordinate <= 0 on a log axis, or not finite, are left out (never drawn at 0).
class FigureRenderer {
 public:
  virtual ~FigureRenderer() = default;
  virtual void write(const FigureSpec& spec, const std::string& pngPath, const std::string& svgPath) = 0;
};

}  // namespace elaston::pipeline
