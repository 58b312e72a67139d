// docs/equations.md is the index from thesis equation numbers to the code that implements them.
// This test keeps it true as the tree grows (it scans the tree, so files added later are checked):
//  - every `thesis N.M` tag in implementation code (libs/, apps/, firmware/ outside tests) has a
//    row naming that file; every row's file exists, holds the tag and the function it names;
//  - everywhere (code, tests, benchmarks, docs) equations are cited one per tag, with the source's
//    prefix: `thesis 2.16`, `Madgwick2010 (25)`; no ranges, no en dashes, no bare "eq." numbers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const fs::path source_dir{BBX_SOURCE_DIR};

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Row {
  std::string tag;       // "thesis 2.16"
  std::string file;      // repository-relative path
  std::string function;  // a name that occurs in the file
  std::size_t line = 0;  // in docs/equations.md
};

std::string trim_code(std::string s) {
  const auto b = s.find_first_not_of(" `");
  const auto e = s.find_last_not_of(" `");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

/// Rows of the table between <!-- equations --> and <!-- /equations -->.
std::vector<Row> doc_rows() {
  std::istringstream in(read(source_dir / "docs" / "equations.md"));
  std::vector<Row> rows;
  std::string line;
  bool inside = false;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line == "<!-- equations -->") inside = true;
    if (line == "<!-- /equations -->") inside = false;
    if (!inside || line.rfind("| thesis ", 0) != 0) continue;
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream cs(line.substr(1));
    while (std::getline(cs, cell, '|')) cells.push_back(trim_code(cell));
    if (cells.size() < 4) {
      ADD_FAILURE() << "docs/equations.md:" << n << ": a row is tag | equation | file | function";
      continue;
    }
    rows.push_back({cells[0], cells[2], cells[3], n});
  }
  return rows;
}

bool is_source(const fs::path& p) {
  static const std::set<std::string> ext{".cpp", ".hpp", ".h", ".c", ".cc", ".ino", ".S"};
  return ext.count(p.extension().string()) != 0;
}

std::vector<fs::path> files_under(const std::vector<std::string>& dirs, bool docs) {
  std::vector<fs::path> out;
  for (const auto& d : dirs) {
    const fs::path root = source_dir / d;
    if (!fs::exists(root)) continue;
    for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
         ++it) {
      const auto name = it->path().filename().string();
      const bool skip = name.rfind("build", 0) == 0 || name == "simavr" || name[0] == '.';
      if (it->is_directory() && skip) {
        it.disable_recursion_pending();
        continue;
      }
      if (!it->is_regular_file()) continue;
      if (is_source(it->path()) || (docs && it->path().extension() == ".md") ||
          name == "CMakeLists.txt") {
        out.push_back(it->path());
      }
    }
  }
  return out;
}

bool implementation(const fs::path& rel) {
  const std::string s = rel.generic_string();
  const bool code = s.rfind("libs/", 0) == 0 || s.rfind("apps/", 0) == 0 || s.rfind("firmware/", 0) == 0;
  if (!code) return false;
  return s.find("/tests/") == std::string::npos && rel.filename() != "CMakeLists.txt";
}

// An equation tag: `thesis N.M` not followed by `.digit` (thesis 2.2.2 is a section).
const std::regex thesis_tag(R"(thesis (\d+\.\d+)(?!\.?\d))");

TEST(Equations, EveryRowPointsAtCodeThatHoldsItsTag) {
  const auto rows = doc_rows();
  ASSERT_FALSE(rows.empty()) << "docs/equations.md has no table rows";
  for (const Row& r : rows) {
    const fs::path p = source_dir / r.file;
    ASSERT_TRUE(fs::is_regular_file(p)) << "docs/equations.md:" << r.line << ": no file " << r.file;
    const std::string text = read(p);
    EXPECT_NE(text.find(r.function), std::string::npos)
        << "docs/equations.md:" << r.line << ": " << r.file << " has no " << r.function;
    EXPECT_NE(text.find(r.tag), std::string::npos)
        << "docs/equations.md:" << r.line << ": " << r.file << " does not cite " << r.tag;
  }
}

TEST(Equations, EveryTagInTheCodeHasARow) {
  std::set<std::pair<std::string, std::string>> listed;
  for (const Row& r : doc_rows()) listed.insert({r.tag, r.file});
  std::size_t tags = 0;
  for (const auto& p : files_under({"libs", "apps", "firmware"}, false)) {
    const fs::path rel = fs::relative(p, source_dir);
    if (!implementation(rel)) continue;
    const std::string text = read(p);
    for (auto m = std::sregex_iterator(text.begin(), text.end(), thesis_tag);
         m != std::sregex_iterator(); ++m) {
      ++tags;
      const std::string tag = "thesis " + (*m)[1].str();
      EXPECT_TRUE(listed.count({tag, rel.generic_string()}) != 0)
          << rel.generic_string() << " cites " << tag << " but docs/equations.md has no row for it";
    }
  }
  EXPECT_GT(tags, 0u);
}

TEST(Equations, OneStylePerSourceAndOneTagPerEquation) {
  // Forbidden: "eq." / "Eq" / "eqs." before a number (no source prefix), ranges of thesis numbers
  // (hyphen or en dash), and a second number riding on one prefix ("thesis N.M, N.K").
  const std::regex bare_eq(R"(\b[Ee]qs?\.? ?\(?\d)");
  const std::regex range(R"([Tt]hesis \d+\.\d+ ?(-|\xE2\x80\x93) ?\d)");
  const std::regex capital(R"(Thesis \d+\.\d+(?!\.?\d))");
  const std::regex riding(R"(thesis \d+\.\d+(, ?| and | ?/ ?)\d+\.\d+(?!\.\d))");
  const std::regex madgwick_bad(R"(Madgwick ?20\d\d,? (eq|\d))");
  const std::regex matlab_label(R"(%Eq\d)");
  const std::vector<std::string> everywhere{"libs", "apps", "firmware", "tests", "bench", "fuzz", "docs"};
  for (const auto& p : files_under(everywhere, true)) {
    const std::string rel = fs::relative(p, source_dir).generic_string();
    std::istringstream in(read(p));
    std::string line;
    std::size_t n = 0;
    while (std::getline(in, line)) {
      ++n;
      // Appendix A's MATLAB labels its lines %Eq1..%Eq6; quoting them is not a citation.
      line = std::regex_replace(line, matlab_label, "%");
      const bool cites = line.find("thesis") != std::string::npos ||
                         std::regex_search(line, bare_eq) ||
                         line.find("Madgwick") != std::string::npos;
      if (!cites) continue;
      const std::string at = rel + ":" + std::to_string(n) + ": ";
      EXPECT_FALSE(std::regex_search(line, bare_eq)) << at << "cite `thesis N.M` / `Madgwick2010 (N)`";
      if (line.find("thesis") != std::string::npos) {
        EXPECT_FALSE(std::regex_search(line, range)) << at << "one tag per equation, no ranges";
        EXPECT_FALSE(std::regex_search(line, riding)) << at << "one `thesis` prefix per number";
      }
      EXPECT_FALSE(std::regex_search(line, capital)) << at << "write `thesis N.M` (lower case)";
      EXPECT_FALSE(std::regex_search(line, madgwick_bad)) << at << "cite as `Madgwick2010 (N)`";
    }
  }
}

}  // namespace
