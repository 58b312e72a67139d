#include "plot.hpp"

#include <cmath>
#include <set>

#include <fmt/format.h>

#include "html.hpp"

namespace bbx::report {
namespace {

using json = nlohmann::ordered_json;

double rounded(double v, int decimals) {
  const double s = std::pow(10.0, decimals);
  const double r = std::round(v * s) / s;
  return r == 0.0 ? 0.0 : r;  // no -0 in the page
}

json axis_encoding(const std::string& field, const Axis& a) {
  json e{{"field", field}, {"type", "quantitative"}, {"title", a.title}};
  if (a.integer_ticks) e["axis"] = {{"tickMinStep", 1}, {"format", "d"}};
  json scale{{"zero", a.zero}};
  if (a.domain) scale["domain"] = json::array({a.domain->first, a.domain->second});
  e["scale"] = scale;
  return e;
}

json series_values(const std::vector<Point>& points, int decimals, std::set<std::string>* series) {
  json values = json::array();
  for (const auto& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) continue;  // never a nan in the page
    values.push_back({{"x", rounded(p.x, decimals)}, {"y", rounded(p.y, decimals)}, {"s", p.series}});
    series->insert(p.series);
  }
  return values;
}

// Dark, distinct in grey scale; dashes and shapes carry the distinction in black and white.
const json series_colours = json::array({"#000000", "#1f4e9a", "#b03a1a", "#5a5a5a", "#2c7a2c"});
const json series_dashes = json::array({json::array({1, 0}), json::array({6, 3}), json::array({2, 2}),
                                        json::array({8, 3, 2, 3}), json::array({12, 4})});
const json series_shapes = json::array({"circle", "triangle-up", "square", "diamond", "cross"});

}  // namespace

Layer line_layer(const std::vector<Point>& points, int decimals, bool path) {
  Layer l;
  std::set<std::string> series;
  l.mark = "line";
  l.mark_props = {{"strokeWidth", 1.5}, {"clip", true}};
  l.values = series_values(points, decimals, &series);
  l.encoding = {{"color", {{"field", "s"}, {"type", "nominal"}, {"title", nullptr},
                           {"scale", {{"range", series_colours}}}}},
                {"strokeDash", {{"field", "s"}, {"type", "nominal"}, {"title", nullptr},
                                {"scale", {{"range", series_dashes}}}}}};
  if (path) {
    for (std::size_t i = 0; i < l.values.size(); ++i) l.values[i]["i"] = i;
    l.encoding["order"] = {{"field", "i"}, {"type", "quantitative"}};
  }
  l.expected_marks = static_cast<int>(series.size());
  return l;
}

Layer circle_layer(double cx, double cy, double radius, const std::string& label) {
  std::vector<Point> pts;
  constexpr int n = 120;
  for (int i = 0; i <= n; ++i) {
    const double a = 2.0 * 3.14159265358979323846 * i / n;
    pts.push_back({cx + radius * std::cos(a), cy + radius * std::sin(a), label});
  }
  Layer l = line_layer(pts, 3, true);
  l.mark_props["strokeWidth"] = 1.0;
  return l;
}

Layer point_layer(const std::vector<Point>& points, int decimals, double size) {
  Layer l;
  std::set<std::string> series;
  l.mark = "point";
  l.mark_props = {{"filled", false}, {"size", size}, {"strokeWidth", 1.2}, {"clip", true}};
  l.values = series_values(points, decimals, &series);
  l.encoding = {{"color", {{"field", "s"}, {"type", "nominal"}, {"title", nullptr},
                           {"scale", {{"range", series_colours}}}}},
                {"shape", {{"field", "s"}, {"type", "nominal"}, {"title", nullptr},
                           {"scale", {{"range", series_shapes}}}}}};
  l.expected_marks = static_cast<int>(l.values.size());
  return l;
}

Layer band_layer(const std::vector<double>& x, const std::vector<double>& lo, const std::vector<double>& hi,
                 const std::string& label) {
  Layer l;
  l.mark = "area";
  l.mark_props = {{"color", "#9a9a9a"}, {"opacity", 0.35}, {"clip", true}};
  for (std::size_t i = 0; i < x.size() && i < lo.size() && i < hi.size(); ++i)
    if (std::isfinite(x[i]) && std::isfinite(lo[i]) && std::isfinite(hi[i]))
      l.values.push_back({{"x", rounded(x[i], 4)}, {"y", rounded(lo[i], 4)}, {"y2", rounded(hi[i], 4)}, {"band", label}});
  l.encoding = {{"y2", {{"field", "y2"}}}};
  l.expected_marks = l.values.empty() ? 0 : 1;
  return l;
}

Layer span_layer(const std::vector<std::pair<double, double>>& spans, const std::string& label) {
  Layer l;
  l.mark = "rect";
  l.mark_props = {{"color", "#bdbdbd"}, {"opacity", 0.45}, {"clip", true}};
  for (const auto& [a, b] : spans)
    if (std::isfinite(a) && std::isfinite(b)) l.values.push_back({{"x", rounded(a, 4)}, {"x2", rounded(b, 4)}, {"span", label}});
  l.encoding = {{"x2", {{"field", "x2"}}}};
  l.expected_marks = static_cast<int>(l.values.size());
  return l;
}

Layer rule_layer(const std::vector<double>& values, bool vertical, const std::string& label) {
  Layer l;
  l.mark = "rule";
  l.mark_props = {{"color", "#000000"}, {"strokeDash", json::array({3, 3})}, {"strokeWidth", 1}, {"clip", true}};
  for (const double v : values)
    if (std::isfinite(v)) l.values.push_back({{vertical ? "x" : "y", rounded(v, 4)}, {"rule", label}});
  l.encoding = vertical ? json{{"vertical", true}} : json{{"vertical", false}};
  l.expected_marks = static_cast<int>(l.values.size());
  return l;
}

json vega_lite_spec(const Plot& p) {
  // The zoom selection binds both scales, so it sits on the first layer that encodes x and y.
  std::size_t zoom_layer = p.layers.size();
  for (std::size_t i = 0; i < p.layers.size() && p.zoom; ++i)
    if (p.layers[i].mark == "line" || p.layers[i].mark == "point") {
      zoom_layer = i;
      break;
    }
  json layers = json::array();
  for (std::size_t i = 0; i < p.layers.size(); ++i) {
    const Layer& l = p.layers[i];
    json mark = l.mark_props;
    mark["type"] = l.mark;
    json enc = l.encoding;
    if (l.mark == "rect") {
      enc = {{"x", axis_encoding("x", p.x)}, {"x2", {{"field", "x2"}}}};
    } else if (l.mark == "rule") {
      const bool vertical = l.encoding.value("vertical", false);
      enc = vertical ? json{{"x", axis_encoding("x", p.x)}} : json{{"y", axis_encoding("y", p.y)}};
    } else {
      enc["x"] = axis_encoding("x", p.x);
      enc["y"] = axis_encoding("y", p.y);
    }
    json layer{{"mark", mark}, {"data", {{"values", l.values}}}, {"encoding", enc}};
    if (i == zoom_layer)
      layer["params"] = json::array({{{"name", "zoom"}, {"select", "interval"}, {"bind", "scales"}}});
    layers.push_back(layer);
  }
  return {{"$schema", "vega-lite/v6"},
          {"title", p.title},
          {"width", p.width},
          {"height", p.height},
          {"layer", layers},
          // One legend per layer: a line's dash and a point's shape are read in black and white.
          {"resolve", {{"scale", {{"color", "independent"}, {"strokeDash", "independent"}, {"shape", "independent"}}}}},
          {"config", {{"font", "DejaVu Sans, Arial, sans-serif"},
                      {"axis", {{"labelFontSize", 11}, {"titleFontSize", 12}, {"gridColor", "#dddddd"}}},
                      {"legend", {{"orient", "bottom"}, {"labelFontSize", 11}, {"labelLimit", 400}, {"symbolStrokeWidth", 1.5}}},
                      {"title", {{"fontSize", 13}, {"anchor", "start"}}}}}};
}

std::string plot_container(const Plot& p, const std::string& caption) {
  json expect = json::array();
  for (std::size_t i = 0; i < p.layers.size(); ++i)
    expect.push_back({{"layer", i}, {"mark", p.layers[i].mark}, {"count", p.layers[i].expected_marks}});
  return fmt::format("<figure class=\"plot\"><div class=\"chart\" id=\"{}\" data-expect=\"{}\"></div>"
                     "<figcaption>{}</figcaption></figure>\n",
                     esc(p.id), esc(expect.dump()), esc(caption));
}

std::string Figures::add(Plot p, const std::string& caption) {
  std::string html = plot_container(p, caption);
  plots.push_back(std::move(p));
  return html;
}

}  // namespace bbx::report
