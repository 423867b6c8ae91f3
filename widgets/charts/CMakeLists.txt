# elaston_charts: QtCharts figures (the pipeline's FigureRenderer) and the live charts of the GUI
# (HistogramChart, FitTable, SweepChart). Users include "charts/<file>.h".
add_library(elaston_charts STATIC
  chart_style.cpp
  figure_chart.cpp
  figure_chart_axes.cpp
  figure_chart_legend.cpp
  figure_chart_items.cpp
  qtcharts_figure_renderer.cpp
  fit_curves.cpp
  histogram_chart.cpp
  fit_table.cpp
  sweep_chart.cpp
)
target_include_directories(elaston_charts PUBLIC ${PROJECT_SOURCE_DIR}/widgets)
target_link_libraries(elaston_charts
  PUBLIC Qt6::Widgets Qt6::Charts elaston_pipeline_spec elaston_stats
  PRIVATE Qt6::Svg elaston_warnings)
