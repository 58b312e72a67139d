#pragma once
// Plots of the report as Vega-Lite specifications (rendered in the page by the inlined vega and
// vega-lite libraries to SVG; docs/bbx-report.md "Plots"). Each plot is a layered chart; each
// layer knows how many marks Vega draws for it, which the page records (data-expect) and the
// browser test checks. Black-and-white legible: series differ by dash pattern and point shape,
// not by colour alone.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace bbx::report {

/// One point of a series in long form.
struct Point {
  double x = 0.0;
  double y = 0.0;
  std::string series;
};

struct Layer {
  std::string mark;          ///< Vega-Lite mark type: line, point, area, rect, rule
  nlohmann::ordered_json mark_props = nlohmann::ordered_json::object();
  nlohmann::ordered_json values = nlohmann::ordered_json::array();  ///< inline data
  nlohmann::ordered_json encoding = nlohmann::ordered_json::object();
  int expected_marks = 0;    ///< SVG items Vega draws (a line per series, a symbol per point...)
};

struct Axis {
  std::string title;  ///< with the unit, e.g. "time from time zero (s)"
  std::optional<std::pair<double, double>> domain;
  bool zero = false;
  bool integer_ticks = false;  ///< ticks at whole numbers only (categories numbered 1..n)
};

struct Plot {
  std::string id;      ///< HTML id of the container
  std::string title;
  Axis x, y;
  std::vector<Layer> layers;
  bool zoom = false;   ///< interactive zoom/pan (scales bound to an interval selection)
  bool equal_axes = false;  ///< same metres per pixel on x and y (maps, projections)
  int width = 620, height = 220;
};

/// Lines, one per distinct series (dash pattern by series). Vega-Lite joins a line's points in
/// x order; `path` joins them in the given order instead (a track, a circle).
[[nodiscard]] Layer line_layer(const std::vector<Point>& points, int decimals = 4, bool path = false);
/// A circle of `radius` about (cx, cy) as a path line (series `label`).
[[nodiscard]] Layer circle_layer(double cx, double cy, double radius, const std::string& label);
/// Points, shape by series.
[[nodiscard]] Layer point_layer(const std::vector<Point>& points, int decimals = 4, double size = 20.0);
/// A shaded band between lo and hi over x (one area).
[[nodiscard]] Layer band_layer(const std::vector<double>& x, const std::vector<double>& lo,
                               const std::vector<double>& hi, const std::string& label);
/// Shaded spans [x0, x1] over the whole height, one rect each.
[[nodiscard]] Layer span_layer(const std::vector<std::pair<double, double>>& spans, const std::string& label);
/// Horizontal (y = value) or vertical (vertical == true: x = value) reference rules.
[[nodiscard]] Layer rule_layer(const std::vector<double>& values, bool vertical, const std::string& label);

/// The Vega-Lite specification.
[[nodiscard]] nlohmann::ordered_json vega_lite_spec(const Plot& p);
/// The container <figure> with its data-expect (mark counts per layer) and caption.
[[nodiscard]] std::string plot_container(const Plot& p, const std::string& caption);

/// Collects the plots of the page in document order (page.cpp inlines their specs).
struct Figures {
  std::vector<Plot> plots;
  /// Adds p and returns its container.
  std::string add(Plot p, const std::string& caption);
};

}  // namespace bbx::report
