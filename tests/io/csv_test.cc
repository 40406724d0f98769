// CSV cells (RFC 4180 quoting), number cells, and CSV files committed atomically.
#include "io/csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/io/io_test_folder.h"

namespace overtake::io {
namespace {

TEST(CsvCell, PlainTextStaysAsItIs) {
  EXPECT_EQ(CsvCell("cav.ab.0"), "cav.ab.0");
  EXPECT_EQ(CsvCell(""), "");
  EXPECT_EQ(CsvCell("single agent (own sensors)"), "single agent (own sensors)");
}

TEST(CsvCell, CommaQuoteAndLineBreakAreQuoted) {
  EXPECT_EQ(CsvCell("x,y"), "\"x,y\"");
  EXPECT_EQ(CsvCell("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvCell("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvCell("a,\"b\"\nc"), "\"a,\"\"b\"\"\nc\"");
}

TEST(CsvLine, JoinsQuotedCellsAndEndsTheLine) {
  EXPECT_EQ(CsvLine({"flow", "mode", "success_ratio"}), "flow,mode,success_ratio\n");
  EXPECT_EQ(CsvLine({"2", "a,b", ""}), "2,\"a,b\",\n");
  EXPECT_EQ(CsvLine({}), "\n");
}

TEST(CsvNumber, LosslessAndEmptyWhenNotFinite) {
  EXPECT_EQ(CsvNumber(0.1), "0.1");
  EXPECT_EQ(CsvNumber(13.21190491013681), "13.21190491013681");
  EXPECT_EQ(CsvNumber(20), "20");
  EXPECT_EQ(CsvNumber(std::numeric_limits<double>::infinity()), "");
  EXPECT_EQ(CsvNumber(std::nan("")), "");
}

TEST(CsvRounded, SignificantDigitsAsPrintfG) {
  EXPECT_EQ(CsvRounded(1.0 / 3.0, 6), "0.333333");
  EXPECT_EQ(CsvRounded(720, 6), "720");
  EXPECT_EQ(CsvRounded(1234567.0, 6), "1.23457e+06");
  EXPECT_EQ(CsvRounded(std::nan(""), 6), "");
}

TEST(CsvFile, HeaderAndRowsCommittedAtOnce) {
  const TestFolder dir("csv");
  CsvFile csv(dir.path() / "e.csv", {"cav", "note"});
  csv.Row({"cav.ab.0", "x,y"});
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "e.csv"));
  csv.Commit();
  EXPECT_EQ(ReadFile(dir.path() / "e.csv"), "cav,note\ncav.ab.0,\"x,y\"\n");
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"e.csv"}));
}

TEST(CsvFile, UncommittedLeavesTheEarlierFile) {
  const TestFolder dir("csv_abandon");
  WriteCsvFile(dir.path() / "e.csv", {"a"}, {{"1"}, {"2"}});
  EXPECT_EQ(ReadFile(dir.path() / "e.csv"), "a\n1\n2\n");
  {
    CsvFile csv(dir.path() / "e.csv", {"a", "b"});
    csv.Row({"3", "4"});
  }
  EXPECT_EQ(ReadFile(dir.path() / "e.csv"), "a\n1\n2\n");
  EXPECT_EQ(dir.Files(), (std::set<std::string>{"e.csv"}));
}

}  // namespace
}  // namespace overtake::io
