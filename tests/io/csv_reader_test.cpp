// Tests of io/csv_reader.hpp, the reader both metrology CSV forms share: comments and the
// byte-order mark are skipped but counted, cells are trimmed and unquoted, the header row and the
// data rows (at least one, at most kMaxPoses, one cell per header column) are read with their
// places, and a number, a pose_id and a weight are checked the one way both forms report.
#include "hexapod/io/csv_reader.hpp"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "hexapod/io/input_limits.hpp"
#include "support/input_errors.hpp"

namespace hexapod::io::csv_reader_test {
namespace {

using Cells = std::vector<std::string>;

const std::string kFile = "f.csv";
const std::string kOneLine = "h\n";

// Every data row of `text` after its header, as cells; the header must have two columns.
std::vector<Cells> rows_of(const std::string& text) {
  CsvReader reader(text, kFile);
  reader.header_row();
  std::vector<Cells> rows;
  Cells cells;
  while (reader.next_row(2, &cells)) rows.push_back(cells);
  return rows;
}

std::string error_of(const std::string& text) {
  return support::input_error_of([&] { rows_of(text); });
}

TEST(CsvReader, SkipsCommentsAndTheByteOrderMarkButCountsTheirLines) {
  const std::string text = "\xEF\xBB\xBF# a comment\n\n  # indented\r\na,b\r\n#\nc,d";
  CsvReader reader(text, kFile);
  EXPECT_EQ(reader.header_row(), "a,b");
  EXPECT_EQ(reader.line(), 4);
  Cells cells;
  ASSERT_TRUE(reader.next_row(2, &cells));
  EXPECT_EQ(cells, (Cells{"c", "d"}));
  EXPECT_EQ(reader.line(), 6);
  EXPECT_EQ(reader.data_row(), 1);
  EXPECT_FALSE(reader.next_row(2, &cells));
}

TEST(CsvReader, CellsAreTrimmedAndUnquoted) {
  CsvReader reader(kOneLine, kFile);
  reader.header_row();  // the messages name line 1
  EXPECT_EQ(reader.cells(" a ,\t\"b, \"\"c\"\"\" ,,\" d \""), (Cells{"a", "b, \"c\"", "", " d "}));
  EXPECT_EQ(reader.cells(""), (Cells{""}));
  EXPECT_EQ(support::input_error_of([&] { reader.cells("a,\"b"); }),
            "f.csv:1: column 2: unterminated quote");
  EXPECT_EQ(support::input_error_of([&] { reader.cells("\"a\"x,b"); }),
            "f.csv:1: column 1: text after the closing quote");
}

TEST(CsvReader, CsvCellReadsBackAsItIs) {
  CsvReader reader(kOneLine, kFile);
  reader.header_row();  // the messages name line 1
  for (const std::string cell : {"P1", "a,b", "say \"hi\"", "#1", " x", "y\t", ""}) {
    EXPECT_EQ(reader.cells(csv_cell(cell)), Cells{cell}) << csv_cell(cell);
  }
  EXPECT_EQ(csv_cell("P1"), "P1");
  EXPECT_EQ(csv_cell("a,b"), "\"a,b\"");
}

TEST(CsvReader, TheHeaderRowIsTheFirstLineThatIsNoComment) {
  EXPECT_EQ(error_of("# only a comment\n\n"),
            "f.csv: no header row (the file is empty or holds only blank and comment lines)");
  EXPECT_EQ(error_of(""),
            "f.csv: no header row (the file is empty or holds only blank and comment lines)");
  // YAML of a kind the tool reads is named as such, at its first line.
  const std::string design = "# a design\nname: x\ngeometry:\n  a: 1\n";
  const std::string message = error_of(design);
  EXPECT_EQ(message.rfind("f.csv:2: this looks like a design, not a metrology CSV", 0), 0u)
      << message;
}

TEST(CsvReader, DataRowsAreAtLeastOneEachAsWideAsTheHeader) {
  EXPECT_EQ(error_of("# c\na,b\n# only comments after the header\n"),
            "f.csv:2: no data rows after the header");
  EXPECT_EQ(error_of("a,b\n1,2\n1,2,3\n"),
            "f.csv:3: expected 2 cells (one per header column), found 3");
  EXPECT_EQ(error_of("a,b\n1\n"), "f.csv:2: expected 2 cells (one per header column), found 1");
  EXPECT_EQ(rows_of("a,b\n1,2\n\n3,\n").size(), 2u);
}

TEST(CsvReader, AtMostMaxPosesDataRows) {
  std::string text = "a,b\n";
  for (int i = 0; i < kMaxPoses; ++i) text += "1,2\n";
  EXPECT_EQ(rows_of(text).size(), static_cast<std::size_t>(kMaxPoses));
  text += "1,2\n";
  EXPECT_EQ(error_of(text), "f.csv:" + std::to_string(kMaxPoses + 2) +
                                ": more than 100000 data rows, the most a metrology CSV may hold");
}

TEST(CsvReader, NumbersAreWholeFiniteDecimalCells) {
  CsvReader reader(kOneLine, kFile);
  reader.header_row();  // the messages name line 1
  EXPECT_EQ(reader.number(0, "x_mm", "+2"), 2.0);
  EXPECT_EQ(reader.number(0, "x_mm", "-1e-3"), -1e-3);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"", "empty cell"},
      {"1 2", "'1 2' is not a number"},
      {"+-1", "'+-1' is not a number"},
      {"inf", "'inf' is not finite"},
      {"1e400", "'1e400' is not finite (it overflows a double)"},
      {"1e-400", "'1e-400' underflows a double (write 0)"},
  };
  for (const auto& [cell, message] : bad) {
    const std::string& text_cell = cell;  // clang before 16 cannot capture a binding
    EXPECT_EQ(support::input_error_of([&] { reader.number(1, "x_mm", text_cell); }),
              "f.csv:1: column x_mm (column 2): " + message);
  }
}

TEST(CsvReader, PoseIdsAreGivenAndUnique) {
  const std::string text = "pose_id\nP1\n\nP2\nP1\n";
  CsvReader reader(text, kFile);
  reader.header_row();
  Cells cells;
  ASSERT_TRUE(reader.next_row(1, &cells));
  EXPECT_EQ(reader.pose_id(0, "pose_id", cells[0]), "P1");
  ASSERT_TRUE(reader.next_row(1, &cells));
  EXPECT_EQ(reader.pose_id(0, "pose_id", cells[0]), "P2");
  ASSERT_TRUE(reader.next_row(1, &cells));
  EXPECT_EQ(support::input_error_of([&] { reader.pose_id(0, "pose_id", cells[0]); }),
            "f.csv:5: column pose_id (column 1): pose_id 'P1' is already used on line 2");
  EXPECT_EQ(support::input_error_of([&] { reader.pose_id(0, "pose_id", ""); }),
            "f.csv:5: column pose_id (column 1): empty cell");
}

TEST(CsvReader, WeightsArePositiveAndAtMostAMillion) {
  CsvReader reader(kOneLine, kFile);
  reader.header_row();  // the messages name line 1
  EXPECT_EQ(reader.weight(3, "weight", "1e6"), 1e6);
  EXPECT_EQ(reader.weight(3, "weight", "1e-9"), 1e-9);
  for (const char* bad : {"0", "-0", "-1"}) {
    EXPECT_EQ(support::input_error_of([&] { reader.weight(3, "weight", bad); }),
              "f.csv:1: column weight (column 4): the weight must be > 0, got '" +
                  std::string(bad) + "'");
  }
  EXPECT_EQ(support::input_error_of([&] { reader.weight(3, "weight", "1000001"); }),
            "f.csv:1: column weight (column 4): '1000001' is out of range: the weight may be at "
            "most 1e+06");
  EXPECT_EQ(support::input_error_of([&] { reader.weight(3, "weight", "x"); }),
            "f.csv:1: column weight (column 4): 'x' is not a number");
}

}  // namespace
}  // namespace hexapod::io::csv_reader_test
