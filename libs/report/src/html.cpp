#include "html.hpp"

#include <cmath>

#include <fmt/format.h>

namespace bbx::report {

std::string esc(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string num(std::optional<double> v, int decimals) {
  if (!v || !std::isfinite(*v)) return "<span class=\"flag\">not available</span>";
  // -0.00 reads as a signed result; a value that rounds to zero is written as 0.
  const double scale = std::pow(10.0, decimals);
  const double value = std::round(*v * scale) == 0.0 ? 0.0 : *v;
  return fmt::format("{:.{}f}", value, decimals);
}

std::string interval(double lo, double hi, int decimals) {
  return fmt::format("[{}, {}]", num(lo, decimals), num(hi, decimals));
}

std::string Table::render() const {
  std::string out = fmt::format("<table id=\"{}\" data-source=\"{}\"", esc(id), esc(source));
  for (const auto& [name, value] : attributes) out += fmt::format(" {}=\"{}\"", name, esc(value));
  out += ">";
  if (!caption.empty()) out += "<caption>" + esc(caption) + "</caption>";
  out += "<thead><tr>";
  for (std::size_t i = 0; i < headers.size(); ++i)
    out += fmt::format("<th data-col=\"{}\">{}</th>", esc(i < columns.size() ? columns[i] : ""), esc(headers[i]));
  out += "</tr></thead><tbody>\n";
  for (const auto& row : rows) {
    out += "<tr>";
    for (const auto& c : row)
      out += c.cls.empty() ? "<td>" + c.html + "</td>" : fmt::format("<td class=\"{}\">{}</td>", c.cls, c.html);
    out += "</tr>\n";
  }
  return out + "</tbody></table>\n";
}

std::string key_value_table(const std::string& id, const std::string& source, const std::vector<KeyValue>& rows) {
  std::string out = fmt::format("<table class=\"kv\" id=\"{}\" data-source=\"{}\"><tbody>\n", esc(id), esc(source));
  for (const auto& r : rows)
    out += fmt::format("<tr data-key=\"{}\"><th>{}</th><td>{}</td></tr>\n", esc(r.key), esc(r.label), r.value_html);
  return out + "</tbody></table>\n";
}

std::string bullet_list(const std::vector<std::string>& items) {
  if (items.empty()) return "<p>none</p>\n";
  std::string out = "<ul>\n";
  for (const auto& i : items) out += "<li>" + esc(i) + "</li>\n";
  return out + "</ul>\n";
}

std::string verdict(bool passed) {
  return passed ? "<span class=\"pass\">pass</span>" : "<span class=\"fail\">FAIL</span>";
}

}  // namespace bbx::report
