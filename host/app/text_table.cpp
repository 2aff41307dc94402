#include "app/text_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

namespace hri::app {

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

namespace {
const std::string& brief(const Column& c) {
  return c.brief.empty() ? c.label : c.brief;
}
}  // namespace

TextTable::TextTable(std::vector<Column> columns) : columns_(std::move(columns)) {}

void TextTable::addRow(std::vector<std::string> cells) {
  cells.resize(columns_.size());
  rows_.push_back(std::move(cells));
}

std::string TextTable::markdown() const {
  std::string out = "|";
  for (const Column& c : columns_) {
    out += " " + c.label + (c.unit.empty() ? "" : " (" + c.unit + ")") + " |";
  }
  out += "\n|";
  for (std::size_t i = 0; i < columns_.size(); ++i) out += "---|";
  out += "\n";
  for (const auto& row : rows_) {
    out += "|";
    for (const std::string& cell : row) out += " " + cell + " |";
    out += "\n";
  }
  return out;
}

std::string TextTable::aligned() const {
  std::vector<std::size_t> width(columns_.size());
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    width[i] = std::max(brief(columns_[i]).size(), columns_[i].unit.size() + 2);
    for (const auto& row : rows_) width[i] = std::max(width[i], row[i].size());
  }
  auto line = [&](auto cell_of) {
    std::string out;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      const std::string cell = cell_of(i);
      const std::string pad(width[i] - cell.size(), ' ');
      if (i > 0) out += "  ";
      out += i == 0 ? cell + pad : pad + cell;
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out + "\n";
  };
  std::string out = line([&](std::size_t i) { return brief(columns_[i]); });
  out += line([&](std::size_t i) {
    return columns_[i].unit.empty() ? std::string() : "(" + columns_[i].unit + ")";
  });
  std::size_t total = 0;
  for (std::size_t w : width) total += w + 2;
  out += std::string(total - 2, '-') + "\n";
  for (const auto& row : rows_) out += line([&](std::size_t i) { return row[i]; });
  return out;
}

}  // namespace hri::app
