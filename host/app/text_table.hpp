#pragma once
// Numbers rounded once and tables laid out from the same cells: a Markdown table for files and an
// aligned text table for the console, each column as wide as its widest cell or label.
#include <string>
#include <vector>

namespace hri::app {

// v rounded to `decimals` places ("%.*f"); "-" when v is not finite.
std::string fixed(double v, int decimals);

struct Column {
  std::string label;  // Markdown heading: "nominal (task) EE speed"
  std::string unit;   // "m/s", or empty
  std::string brief;  // console heading, short: "EE task" (empty: the label)
};

class TextTable {
 public:
  explicit TextTable(std::vector<Column> columns);
  // One cell per column (missing cells print empty, extra cells are dropped).
  void addRow(std::vector<std::string> cells);
  // "| label (unit) | ... |", the separator row, then the rows.
  std::string markdown() const;
  // Label line, unit line, a rule, then the rows; the first column left-aligned, the others
  // right-aligned; two spaces between columns.
  std::string aligned() const;

 private:
  std::vector<Column> columns_;
  std::vector<std::vector<std::string>> rows_;
};

}  // namespace hri::app
