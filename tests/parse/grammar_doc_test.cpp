// The doc tables of docs/dump-format.md are the contract; the code tables must equal them row by
// row (STYLE.md section 4: the grammar is data).
#include <bbx/parse/diagnostic.hpp>
#include <bbx/parse/grammar.hpp>
#include <bbx/imu/sample.hpp>

#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_paths.hpp"

namespace {

using Row = std::vector<std::string>;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(' ');
  const auto e = s.find_last_not_of(' ');
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

// Splits a markdown row on " | ", honouring "\|" escapes.
Row cells(const std::string& line) {
  Row out;
  std::string cur;
  const std::string body = line.substr(1, line.size() - 2);
  for (std::size_t i = 0; i < body.size(); ++i) {
    if (body[i] == '\\' && i + 1 < body.size() && body[i + 1] == '|') {
      cur.push_back('|');
      ++i;
    } else if (body[i] == '|') {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur.push_back(body[i]);
    }
  }
  out.push_back(trim(cur));
  return out;
}

// Rows of the table between `<!-- open -->` and `<!-- close -->` (header and rule skipped).
std::vector<Row> doc_table(const std::string& open, const std::string& close) {
  const std::string doc = bbx::parse::test::read(bbx::parse::test::source_dir() / "docs" /
                                                 "dump-format.md");
  const auto b = doc.find("<!-- " + open + " -->");
  EXPECT_NE(b, std::string::npos) << open;
  if (b == std::string::npos) return {};
  const auto e = doc.find("<!-- " + close + " -->", b);
  std::istringstream in(doc.substr(b, e - b));
  std::string line;
  std::vector<Row> rows;
  int seen = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] != '|') continue;
    if (++seen <= 2) continue;
    rows.push_back(cells(line));
  }
  return rows;
}

void expect_same(const std::string& key, std::span<const bbx::parse::FieldSpec> code) {
  const auto rows = doc_table("grammar:" + key, "/grammar");
  ASSERT_EQ(rows.size(), code.size()) << "table " << key;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE("table " + key + " row " + std::to_string(i + 1));
    ASSERT_EQ(rows[i].size(), 6u);
    EXPECT_EQ(rows[i][0], std::to_string(i + 1));
    EXPECT_EQ(rows[i][1], code[i].name);
    EXPECT_EQ(rows[i][2], bbx::parse::type_name(code[i]));
    EXPECT_EQ(rows[i][3], code[i].unit);
    EXPECT_EQ(rows[i][4], code[i].defs_h);
    EXPECT_EQ(rows[i][5], code[i].meaning);
  }
}

TEST(GrammarDoc, FactoryTable) { expect_same("f", bbx::parse::factory_fields); }
TEST(GrammarDoc, PowerOnTable) { expect_same("l", bbx::parse::poweron_fields); }
TEST(GrammarDoc, ImuHeaderTable) { expect_same("m_header", bbx::parse::imu_header_fields); }
TEST(GrammarDoc, ImuRecordTable) { expect_same("m_record", bbx::parse::imu_record_fields); }
TEST(GrammarDoc, GpsHeaderTable) { expect_same("g_header", bbx::parse::gps_header_fields); }
TEST(GrammarDoc, GpsRecordTable) { expect_same("g_record", bbx::parse::gps_record_fields); }
// Format 2 (docs/dump-format.md section 13).
TEST(GrammarDoc, PowerOnV2Table) { expect_same("l_v2", bbx::parse::poweron_fields_v2); }
TEST(GrammarDoc, ImuHeaderV2Table) { expect_same("m_header_v2", bbx::parse::imu_header_fields_v2); }
TEST(GrammarDoc, GpsRecordV2Table) { expect_same("g_record_v2", bbx::parse::gps_record_fields_v2); }
TEST(GrammarDoc, HealthTable) { expect_same("h", bbx::parse::health_fields); }
TEST(GrammarDoc, EventHeaderTable) { expect_same("e_header", bbx::parse::event_header_fields); }
TEST(GrammarDoc, EventRecordTable) { expect_same("e_record", bbx::parse::event_record_fields); }

TEST(GrammarDoc, EveryDefsHFieldHasAPlace) {
  // Thesis Appendix B.1: every stored CF_*/CFG_* (lines 120-227), OP_*/OPC_* (53-109) and
  // gps_dados field (321-340), typed here from the thesis, must appear in a table.
  const std::vector<std::string> defs = {
      "CF_OK", "CF_DATA", "CF_LOCAL", "CFG_PADRAO", "CFG_LOCAL", "CFG_PADRAO_BIN",
      "CFG_LOCAL_BIN", "CF_WHO", "CF_FA", "CF_BW", "CF_QTD", "CF_ESC_AC", "CF_ESC_GI", "CF_AX",
      "CF_AY", "CF_AZ", "CF_TP", "CF_GX", "CF_GY", "CF_GZ", "CF_AX_SOMA", "CF_AY_SOMA",
      "CF_AZ_SOMA", "CF_TP_SOMA", "CF_GX_SOMA", "CF_GY_SOMA", "CF_GZ_SOMA", "CF_AX_PRI",
      "CF_AY_PRI", "CF_AZ_PRI", "CF_TP_PRI", "CF_GX_PRI", "CF_GY_PRI", "CF_GZ_PRI", "CF_AX_ULT",
      "CF_AY_ULT", "CF_AZ_ULT", "CF_TP_ULT", "CF_GX_ULT", "CF_GY_ULT", "CF_GZ_ULT", "CF_ST_OK",
      "CF_ST_OFF_AX", "CF_ST_OFF_AY", "CF_ST_OFF_AZ", "CF_ST_OFF_GX", "CF_ST_OFF_GY",
      "CF_ST_OFF_GZ", "CF_ST_ON_AX", "CF_ST_ON_AY", "CF_ST_ON_AZ", "CF_ST_ON_GX", "CF_ST_ON_GY",
      "CF_ST_ON_GZ", "CF_ST_REG_AX", "CF_ST_REG_AY", "CF_ST_REG_AZ", "CF_ST_REG_GX",
      "CF_ST_REG_GY", "CF_ST_REG_GZ", "CF_ST_TOL_AX", "CF_ST_TOL_AY", "CF_ST_TOL_AZ",
      "CF_ST_TOL_GX", "CF_ST_TOL_GY", "CF_ST_TOL_GZ", "CF_MAG_OK", "CF_STH_OK", "CF_STH_HX",
      "CF_STH_HY", "CF_STH_HZ", "CF_HX_ASA", "CF_HY_ASA", "CF_HZ_ASA", "CF_HX_OFF", "CF_HY_OFF",
      "CF_HZ_OFF", "CF_HX_ESC", "CF_HY_ESC", "CF_HZ_ESC", "CF_AX_X_CIMA", "CF_AX_X_BAIXO",
      "CF_AX_Y_CIMA", "CF_AX_Y_BAIXO", "CF_AX_Z_CIMA", "CF_AX_Z_BAIXO", "CF_HX_MIN", "CF_HX_MAX",
      "CF_HY_MIN", "CF_HY_MAX", "CF_HZ_MIN", "CF_HZ_MAX",
      "OP_OK", "OP_BATEU", "OP_ST_OK", "OP_STH_OK", "OP_CF_OK", "OP_CFH_OK", "OPC_FREQ_AG",
      "OPC_BW_AG", "OPC_ESC_AC", "OPC_ESC_GI", "OPC_QTD_AG", "OPC_AX", "OPC_AY", "OPC_AZ",
      "OPC_TP", "OPC_GX", "OPC_GY", "OPC_GZ", "OPC_QTD_MG", "OPC_ESC_MG", "OPC_HX", "OPC_HY",
      "OPC_HZ", "OP_FREQ_AG", "OP_BW_AG", "OP_ESC_AC", "OP_ESC_GI", "OP_ESC_MG", "OP_LIM_AX",
      "OP_LIM_AY", "OP_LIM_AZ", "OP_LIM_GX", "OP_LIM_GY", "OP_LIM_GZ", "OP_MPU_ADR",
      "OP_GPS_ADR", "OP_DISP_TP", "OP_DISP_AX", "OP_DISP_AY", "OP_DISP_AZ", "OP_DISP_GX",
      "OP_DISP_GY", "OP_DISP_GZ", "OP_BRK", "OP_ULT_ADR", "OP_AC_DATA", "OP_AC_HORA",
      "GPS_STATUS", "GPS_HORA", "GPS_DATA", "GPS_LAT", "GPS_NS", "GPS_LONG", "GPS_EW",
      "GPS_VEL_NOS", "GPS_CURSO", "GPS_PDOP", "GPS_HDOP", "GPS_VDOP", "GPS_VEL_KPH",
      "GPS_VEL_UN", "GPS_FIX", "GPS_QTD_SAT", "GPS_ALT", "GPS_ALT_UN", "GPS_ADR_SRAM"};
  std::map<std::string, int> found;
  for (const auto table : {std::span<const bbx::parse::FieldSpec>(bbx::parse::factory_fields),
                           std::span<const bbx::parse::FieldSpec>(bbx::parse::poweron_fields),
                           std::span<const bbx::parse::FieldSpec>(bbx::parse::gps_record_fields)}) {
    for (const auto& f : table) ++found[std::string(f.defs_h)];
  }
  for (const auto& d : defs) EXPECT_EQ(found[d], 1) << d << " must appear exactly once";
}

TEST(GrammarDoc, SampleFlagsTable) {
  const auto rows = doc_table("flags", "/flags");
  ASSERT_EQ(rows.size(), bbx::imu::sample_flags.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& f = bbx::imu::sample_flags[i];
    EXPECT_EQ(rows[i][0], std::to_string(i));
    EXPECT_EQ(rows[i][1], std::to_string(static_cast<unsigned>(f.flag)));
    EXPECT_EQ(static_cast<unsigned>(f.flag), 1u << i);
    EXPECT_EQ(rows[i][2], f.name);
  }
}

TEST(GrammarDoc, DiagnosticKindsTable) {
  const std::string doc = bbx::parse::test::read(bbx::parse::test::source_dir() / "docs" /
                                                 "dump-format.md");
  const auto b = doc.find("| kind | severity | when |");
  ASSERT_NE(b, std::string::npos);
  std::istringstream in(doc.substr(b));
  std::string line;
  std::vector<std::string> names;
  int seen = 0;
  while (std::getline(in, line) && !line.empty() && line[0] == '|') {
    if (++seen <= 2) continue;
    names.push_back(cells(line)[0]);
  }
  ASSERT_EQ(names.size(), bbx::parse::diag_kind_count);
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(names[i], bbx::parse::to_string(static_cast<bbx::parse::DiagKind>(i)));
  }
}

}  // namespace

namespace structure {

using namespace bbx::parse;

std::string unquote(const std::string& cell) {
  return cell.size() >= 2 && cell.front() == '`' && cell.back() == '`'
             ? cell.substr(1, cell.size() - 2)
             : cell;
}

// The example dump of docs/dump-format.md section 10, one string per line.
std::vector<std::string> example_lines() {
  const std::string doc = test::read(test::source_dir() / "docs" / "dump-format.md");
  const auto sec = doc.find("## 10. Example");
  const auto b = doc.find("```\n", sec) + 4;
  const auto e = doc.find("```", b);
  std::vector<std::string> lines;
  std::istringstream in(doc.substr(b, e - b));
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

// Applies every row of the doc table `name` to the dump `base` (one string per line): the line is
// inserted or substituted where the row says, and the row's diagnostic must appear at that line.
void check_structure_table(const std::vector<std::string>& base, const std::string& name) {
  ASSERT_GT(base.size(), 20u);
  {
    std::string clean;
    for (const auto& l : base) clean += l + "\n";
    const ParseResult r = parse_dump(clean);
    ASSERT_EQ(r.error_count(), 0u) << "the base dump parses cleanly";
    ASSERT_TRUE(r.diagnostics.empty()) << r.diagnostics.front().message;
  }
  const auto rows = doc_table(name, "/" + name);
  ASSERT_GE(rows.size(), 10u);
  for (const Row& row : rows) {
    ASSERT_EQ(row.size(), 4u);
    const std::string line = unquote(row[0]);
    const std::string where = row[1];
    SCOPED_TRACE("'" + line + "' " + where);
    std::vector<std::string> lines = base;
    const auto index_of = [&](const std::string& prefix) {
      for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i] == prefix) return i;  // an exact line first (`#[e` is not `#[end]#`)
      }
      for (std::size_t i = 0; i < lines.size(); ++i) {
        if (lines[i].rfind(prefix, 0) == 0) return i;
      }
      ADD_FAILURE() << "no line " << prefix;
      return std::size_t{0};
    };
    std::size_t at = 0;  // 0-based index of the inserted or replaced line
    if (where == "after the first m record") {
      at = index_of("0 0 ") + 1;
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), line);
    } else if (where.rfind("after ", 0) == 0) {
      at = index_of(unquote(where.substr(6))) + 1;
      lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(at), line);
    } else if (where.rfind("instead of ", 0) == 0) {
      at = index_of(unquote(where.substr(11)));
      lines[at] = line;
    } else {
      FAIL() << "unknown place " << where;
    }
    std::string dump;
    for (const auto& l : lines) dump += l + "\n";
    const ParseResult r = parse_dump(dump);
    const std::size_t no = at + 1;
    if (row[2] == "-") {
      EXPECT_EQ(r.error_count(), 0u);
      for (const Diagnostic& d : r.diagnostics) EXPECT_NE(d.line, no) << d.message;
      continue;
    }
    bool found = false;
    for (const Diagnostic& d : r.diagnostics) {
      found = found || (d.line == no && to_string(d.kind) == row[2] &&
                        to_string(d.severity) == row[3]);
    }
    EXPECT_TRUE(found) << "expected " << row[2] << " " << row[3] << " at line " << no;
  }
}

TEST(GrammarDoc, StructureDamageTable) { check_structure_table(example_lines(), "structure"); }

// Format 2 (dump-format.md 13.7): the same rules know #[bbx 2]#, #[h, h]#, #[e and e]#.
TEST(GrammarDoc, StructureDamageTableFormat2) {
  check_structure_table(
      split_lines(test::read(test::source_dir() / "testdata" / "rig" / "e2e_short_crash" / "dump.txt")),
      "structure2");
}

TEST(GrammarDoc, LinesAfterTheEndMarkerAreConsole) {
  std::string dump;
  for (const auto& l : example_lines()) dump += l + "\n";
  const ParseResult once = parse_dump(dump);
  const ParseResult twice = parse_dump(dump + dump);
  EXPECT_EQ(twice.error_count(), 0u);
  EXPECT_EQ(twice.imu.samples.size(), once.imu.samples.size());
  EXPECT_EQ(twice.counts.console, once.counts.console + once.counts.total_lines);
}

TEST(GrammarDoc, EveryLineOfADuplicateSectionIsReported) {
  std::vector<std::string> lines = example_lines();
  std::size_t begin = 0;
  std::size_t end = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i] == "#[m") begin = i;
    if (lines[i].rfind("m]#", 0) == 0) end = i;
  }
  std::vector<std::string> dup(lines.begin() + static_cast<std::ptrdiff_t>(begin),
                               lines.begin() + static_cast<std::ptrdiff_t>(end) + 1);
  lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(end) + 1, dup.begin(), dup.end());
  std::string dump;
  for (const auto& l : lines) dump += l + "\n";
  const ParseResult r = parse_dump(dump);
  for (std::size_t k = 0; k < dup.size() - 1; ++k) {  // the begin line and every record line
    const std::size_t no = end + 2 + k;
    bool found = false;
    for (const Diagnostic& d : r.diagnostics) {
      found = found || (d.line == no && d.kind == DiagKind::duplicate_section &&
                        d.severity == Severity::error);
    }
    EXPECT_TRUE(found) << "line " << no << ": " << lines[no - 1];
  }
}

}  // namespace structure
