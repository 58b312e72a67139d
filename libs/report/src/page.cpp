#include "page.hpp"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "html.hpp"
#include "scripts.hpp"

namespace bbx::report {
namespace {

// Screen and print (A4, black and white): tables and plots never split across pages, every
// event section starts a page.
constexpr const char* stylesheet = R"css(
body { font-family: "DejaVu Sans", Arial, sans-serif; font-size: 10.5pt; color: #000; background: #fff;
       max-width: 190mm; margin: 1em auto; padding: 0 1em; }
h1 { font-size: 17pt; margin-bottom: 0.2em; overflow-wrap: anywhere; } h2 { font-size: 14pt; border-bottom: 1.5pt solid #000; margin-top: 1.4em; }
h3 { font-size: 11.5pt; margin-bottom: 0.3em; }
table { border-collapse: collapse; margin: 0.4em 0 0.8em; font-size: 8.5pt; }
th, td { border: 0.5pt solid #555; padding: 1.5pt 4pt; text-align: left; vertical-align: top; }
thead th { background: #e8e8e8; } caption { text-align: left; font-weight: bold; padding: 2pt 0; }
table.kv td { overflow-wrap: anywhere; }
table.num td, table.num th { white-space: nowrap; } table.num th { white-space: normal; }
table.num.wide { font-size: 7.5pt; }
table.kv th { width: 13em; background: #f2f2f2; font-weight: normal; }
code.hash { font-size: 8pt; word-break: break-all; }
.flag { font-style: italic; } .fail { font-weight: bold; text-decoration: underline; } .pass { font-weight: normal; }
figure.plot { margin: 0.6em 0 1em; page-break-inside: avoid; break-inside: avoid; }
figcaption { font-size: 8.5pt; max-width: 170mm; }
section.event, section.precrash { page-break-before: always; break-before: page; }
tr { page-break-inside: avoid; break-inside: avoid; }
.header { font-size: 9.5pt; }
@page { size: A4; margin: 14mm 12mm; }
@media print { body { max-width: none; margin: 0; padding: 0; } a { color: #000; } }
)css";

// Renders every plot (vega-lite -> vega -> SVG); a failure is a console error and marks the plot.
constexpr const char* render_script = R"js(
(function () {
  var plots = JSON.parse(document.getElementById('bbx-plot-specs').textContent);
  var jobs = plots.map(function (p) {
    var el = document.getElementById(p.id);
    try {
      var view = new vega.View(vega.parse(vegaLite.compile(p.spec).spec), { renderer: 'svg', container: el, hover: true });
      return view.runAsync().then(function () { el.setAttribute('data-rendered', 'svg'); },
        function (err) { el.setAttribute('data-rendered', 'error'); console.error('plot ' + p.id + ': ' + err); });
    } catch (err) {
      el.setAttribute('data-rendered', 'error');
      console.error('plot ' + p.id + ': ' + err);
      return Promise.resolve();
    }
  });
  Promise.all(jobs).then(function () { document.body.setAttribute('data-plots-done', String(plots.length)); });
})();
)js";

/// JSON inside <script>: "</" would end the element.
std::string script_safe(std::string text) {
  for (std::size_t pos = 0; (pos = text.find("</", pos)) != std::string::npos; pos += 3) text.replace(pos, 2, "<\\/");
  return text;
}

std::string inline_script(std::string_view js) {
  std::string lower(js.substr(0, js.size()));
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (lower.find("</script") != std::string::npos) throw std::logic_error("embedded script contains </script");
  return "<script>" + std::string(js) + "</script>\n";
}

}  // namespace

std::string render_page(const PageParts& parts, const Figures& figures) {
  nlohmann::ordered_json specs = nlohmann::ordered_json::array();
  for (const auto& p : figures.plots) specs.push_back({{"id", p.id}, {"spec", vega_lite_spec(p)}});
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  out += "<meta name=\"generator\" content=\"bbx-report; plots: " + esc(scripts::versions) + "\">\n";
  out += "<title>" + esc(parts.title) + "</title>\n<style>" + stylesheet + "</style>\n</head>\n<body>\n";
  out += "<h1>" + esc(parts.title) + "</h1>\n<div class=\"header\">" + parts.header_html + "</div>\n";
  out += parts.body_html;
  out += "<script type=\"application/json\" id=\"bbx-plot-specs\">" + script_safe(specs.dump()) + "</script>\n";
  out += inline_script(scripts::vega_js);
  out += inline_script(scripts::vega_lite_js);
  out += "<script>" + std::string(render_script) + "</script>\n</body>\n</html>\n";
  return out;
}

}  // namespace bbx::report
