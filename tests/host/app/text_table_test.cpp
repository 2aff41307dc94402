// Numbers rounded once and the same cells laid out as Markdown and as aligned text.
#include "app/text_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace hri::app {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(Fixed, RoundsHalfAwayAsPrintfAndMarksNonFinite) {
  EXPECT_EQ(fixed(0.4736, 3), "0.474");  // rounded, not truncated (the old table said 0.473)
  EXPECT_EQ(fixed(0.35, 2), "0.35");
  EXPECT_EQ(fixed(12.0, 0), "12");
  EXPECT_EQ(fixed(NAN, 3), "-");
  EXPECT_EQ(fixed(INFINITY, 3), "-");
}

TEST(TextTable, MarkdownHasOneCellPerColumn) {
  TextTable t({{"behaviour", "", ""}, {"min distance", "m", "min dist"}});
  t.addRow({"B1", "0.085"});
  t.addRow({"B2"});  // missing cell: empty
  EXPECT_EQ(t.markdown(),
            "| behaviour | min distance (m) |\n|---|---|\n| B1 | 0.085 |\n| B2 |  |\n");
}

TEST(TextTable, AlignedColumnsFitTheirWidestLabelOrCell) {
  TextTable t({{"id", "", ""},
               {"first deviation at", "m", "1st dev."},
               {"collisions while moving", "", "collisions"}});
  t.addRow({"B1", "0.474", "0"});
  t.addRow({"custom-long", "12.000", "13"});
  const auto l = lines(t.aligned());
  ASSERT_EQ(l.size(), 5u);
  EXPECT_EQ(l[0], "id           1st dev.  collisions");
  EXPECT_EQ(l[1], "                  (m)");
  EXPECT_EQ(l[2], std::string(11 + 2 + 8 + 2 + 10, '-'));
  EXPECT_EQ(l[3], "B1              0.474           0");
  EXPECT_EQ(l[4], "custom-long    12.000          13");
  // Every value ends where its heading ends: the columns line up whatever the widths.
  for (std::size_t i = 3; i < l.size(); ++i) EXPECT_EQ(l[i].size(), l[0].size());
}

}  // namespace
}  // namespace hri::app
