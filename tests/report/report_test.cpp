// libs/report unit tests (ctest label report): parameter validation, number text, the output
// set, and whole reports of bundled rig dumps: same inputs give the same bytes, one event section
// per crash of the scenario's truth (sim.json), no "nan".
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include <bbx/io/exit_code.hpp>
#include <bbx/io/input.hpp>
#include <bbx/report/report.hpp>

#include "html.hpp"  // libs/report/src: the number text under test

namespace {

const std::string rig = BBX_RIG_DIR;

bbx::report::ReportParams params() {
  bbx::report::ReportParams p;
  p.analysis_date = "2026-12-16";
  p.command_line = "bbx-report test";
  return p;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t pos = 0; (pos = text.find(what, pos)) != std::string::npos; pos += what.size()) ++n;
  return n;
}

std::size_t truth_crashes(const std::string& scenario) {
  std::ifstream in(rig + "/" + scenario + "/sim.json");
  return nlohmann::json::parse(in).at("crashes").size();
}

TEST(ReportParams, Validate) {
  auto p = params();
  EXPECT_TRUE(p.validate().empty());
  p.analysis_date = "";
  EXPECT_FALSE(p.validate().empty());
  p.analysis_date = "16/12/2026";
  EXPECT_FALSE(p.validate().empty());
  p = params();
  p.plot_decimation = 0;
  EXPECT_FALSE(p.validate().empty());
  p = params();
  p.case_fields.emplace_back("", "x");
  EXPECT_FALSE(p.validate().empty());
}

TEST(Html, NumberTextNeverNan) {
  using bbx::report::num;
  EXPECT_EQ(num(1.005, 1), "1.0");
  EXPECT_EQ(num(-0.001, 2), "0.00");  // no signed zero
  EXPECT_EQ(num(std::nullopt, 2).find("nan"), std::string::npos);
  EXPECT_NE(num(std::numeric_limits<double>::quiet_NaN(), 2).find("not available"), std::string::npos);
  EXPECT_EQ(bbx::report::esc("<a href=\"x\">&'"), "&lt;a href=&quot;x&quot;&gt;&amp;&#39;");
}

TEST(Report, NotADumpIsInvalid) {
  bbx::io::Input in;
  in.name = "x.txt";
  in.bytes = "hello\n";
  try {
    (void)bbx::report::make_report({&in, nullptr, nullptr}, params());
    FAIL() << "no failure";
  } catch (const bbx::io::Failure& f) {
    EXPECT_EQ(f.code(), bbx::io::ExitCode::invalid);
  }
}

TEST(Report, TwoEventsDeterministicAndComplete) {
  const auto dump = bbx::io::read_input(rig + "/two_events/dump.txt");
  const auto factory = bbx::io::read_input(rig + "/factory_calibration/dump.txt");
  const bbx::report::ReportInputs in{&dump, nullptr, &factory};
  const auto a = bbx::report::make_report(in, params());
  const auto b = bbx::report::make_report(in, params());
  ASSERT_EQ(a.files.size(), b.files.size());
  const auto names = bbx::report::output_names(in);
  ASSERT_EQ(a.files.size(), names.size());
  for (std::size_t i = 0; i < a.files.size(); ++i) {
    EXPECT_EQ(a.files[i].first, names[i]);
    EXPECT_TRUE(a.files[i].second == b.files[i].second) << a.files[i].first << " differs between two runs";
  }
  const std::string& html = a.files.front().second;
  EXPECT_EQ(a.events, truth_crashes("two_events"));
  EXPECT_EQ(count(html, "<section class=\"event\""), truth_crashes("two_events"));
  EXPECT_EQ(count(html, "<section class=\"precrash\""), truth_crashes("two_events"));
  const std::string text = html.substr(0, html.find("<script"));
  EXPECT_FALSE(std::regex_search(text, std::regex("\\bnan\\b", std::regex::icase)));
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org"));  // only SVG namespaces, no fetch
}

}  // namespace
