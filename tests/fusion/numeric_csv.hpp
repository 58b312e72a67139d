#pragma once
// Test helper: a numeric CSV with a header line (reference files in testdata/ref/, bbx-fuse
// output). Throws on a malformed file so a broken reference cannot pass silently.
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace bbx::fusion::test {

struct NumericCsv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;

  [[nodiscard]] std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
};

inline NumericCsv read_numeric_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  NumericCsv t;
  std::string line, cell;
  if (!std::getline(in, line)) throw std::runtime_error("empty " + path);
  std::stringstream hs(line);
  while (std::getline(hs, cell, ',')) t.names.push_back(cell);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<double> row;
    std::stringstream ls(line);
    while (std::getline(ls, cell, ',')) row.push_back(std::stod(cell));
    if (row.size() != t.names.size()) throw std::runtime_error("ragged row in " + path);
    t.rows.push_back(std::move(row));
  }
  return t;
}

}  // namespace bbx::fusion::test
