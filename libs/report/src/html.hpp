#pragma once
// HTML building blocks of the report: escaping, number text (never "nan": a missing or
// non-finite number is written as a flag in words), intervals and tables whose cells name the
// machine-output column they show (data-col), so tests can compare them with those files.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace bbx::report {

[[nodiscard]] std::string esc(std::string_view text);

/// Fixed-point text with `decimals` digits; "not available" for nullopt or a non-finite value.
[[nodiscard]] std::string num(std::optional<double> v, int decimals);
/// "[lo, hi]" with `decimals` digits.
[[nodiscard]] std::string interval(double lo, double hi, int decimals);

/// A table cell: text already escaped/marked up; `cls` adds a class (e.g. "flag").
struct Cell {
  std::string html;
  std::string cls;
};

/// A table; `source` names the machine output its numbers come from (data-source), each column
/// the column or key in it (data-col, "" for none).
struct Table {
  std::string id;
  std::string caption;
  std::string source;
  std::vector<std::pair<std::string, std::string>> attributes;  ///< extra (name, value) on <table>
  std::vector<std::string> headers;   ///< shown text (escaped by render)
  std::vector<std::string> columns;   ///< data-col per header
  std::vector<std::vector<Cell>> rows;
  [[nodiscard]] std::string render() const;
};

/// A two-column key/value table: one row per item, the key in data-key.
struct KeyValue {
  std::string label;      ///< shown (escaped)
  std::string key;        ///< data-key ("" none)
  std::string value_html; ///< already marked up
};
[[nodiscard]] std::string key_value_table(const std::string& id, const std::string& source,
                                          const std::vector<KeyValue>& rows);

/// <ul> of escaped items (an empty list renders "none").
[[nodiscard]] std::string bullet_list(const std::vector<std::string>& items);

/// "pass" / "FAIL" marked up for colour-independent reading (text, not only colour).
[[nodiscard]] std::string verdict(bool passed);

}  // namespace bbx::report
