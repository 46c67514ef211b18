// The CSV writer and reader (RFC 4180).
#include <gtest/gtest.h>

#include <cmath>

#include "harness/core/csv.h"

namespace shadebench {
namespace {

TEST(Csv, RoundTripsQuotesCommasAndNewlines) {
  CsvTable t;
  t.header = {"case", "note", "value"};
  t.rows = {{"a", "plain", "1"}, {"b,c", "say \"hi\"\nthen go", ""}, {"d", "", "inf"}};
  std::string text = to_csv(t);
  CsvTable back = parse_csv(text, "test");
  EXPECT_EQ(back.header, t.header);
  EXPECT_EQ(back.rows, t.rows);
  EXPECT_EQ(back.column("note"), 1);
  EXPECT_EQ(back.column("missing"), -1);
}

TEST(Csv, MalformedInputIsAnErrorWithItsRow) {
  EXPECT_THROW(parse_csv("a,b\n1,2,3\n", "x.csv"), std::runtime_error);
  EXPECT_THROW(parse_csv("a,b\n\"1,2\n", "x.csv"), std::runtime_error);
  EXPECT_THROW(parse_csv("", "x.csv"), std::runtime_error);
}

TEST(Csv, NumbersRoundTripAndSpellNonFinites) {
  EXPECT_EQ(format_number(0.1), "0.1");
  EXPECT_EQ(std::stod(format_number(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(format_number(INFINITY), "inf");
  EXPECT_EQ(format_number(-INFINITY), "-inf");
  EXPECT_EQ(format_number(NAN), "nan");
}

}  // namespace
}  // namespace shadebench
