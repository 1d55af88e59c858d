#include "liftdyn/io/lift_data.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

const std::string kHeader = "name,a0,L,h,m1,m2,J1,J2,J3,Js,Cs,K,C,R,t1,t2,gamma1,gamma2,gamma3";
const std::string kRow =
    "Lift,36.2,71,2.5,1.075e6,1.075e6,1.05e7,1.05e7,9.2e8,5.97e8,4.77e9,3e7,1.5e9,2.07,2,4,0,0,0";

std::string parse_error(const std::string& csv) {
  std::istringstream in(csv);
  try {
    parse_lift_table(in, "lifts.csv");
  } catch (const LiftDataError& e) {
    return e.what();
  }
  return "";
}

TEST(LiftData, BundledFileHasTheSevenLiftsOfTable1) {
  const LiftTable table = test::bundled_lifts();
  ASSERT_EQ(table.lifts.size(), 7u);
  for (const auto& record : table.lifts) {
    for (const char* key : {"a0", "a_cr", "a_prime", "a_dprime", "n"}) {
      EXPECT_TRUE(record.published.count(key)) << record.parameters.name << " lacks pub_" << key;
    }
    EXPECT_EQ(record.published.at("a0"), record.parameters.a0);
    EXPECT_FALSE(record.source.empty());
  }
  EXPECT_EQ(table.find("goupitan2").parameters.K, 3.0e7);
}

TEST(LiftData, EmbeddedCopyEqualsTheFile) {
  const LiftTable embedded = bundled_lift_table();
  const LiftTable file = test::bundled_lifts();
  ASSERT_EQ(embedded.lifts.size(), file.lifts.size());
  for (std::size_t i = 0; i < file.lifts.size(); ++i) {
    EXPECT_EQ(embedded.lifts[i].parameters.name, file.lifts[i].parameters.name);
    EXPECT_EQ(embedded.lifts[i].parameters.R, file.lifts[i].parameters.R);
  }
}

TEST(LiftData, CommentsUnknownColumnsOptionalAndQuotedCells) {
  std::istringstream in("# comment\n" + kHeader + ",extra,H,source,pub_a_cr\n\n# another\n" + kRow +
                        ",kept,,\"a, quoted\",18.7\n");
  const LiftTable table = parse_lift_table(in, "x.csv");
  ASSERT_EQ(table.lifts.size(), 1u);
  EXPECT_FALSE(table.lifts[0].parameters.H.has_value());
  EXPECT_EQ(table.lifts[0].source, "a, quoted");
  EXPECT_EQ(table.lifts[0].published.at("a_cr"), 18.7);
  EXPECT_EQ(table.lifts[0].line, 5);
}

TEST(LiftData, MissingColumnIsNamed) {
  const std::string header = kHeader.substr(0, kHeader.rfind(','));  // drop gamma3
  const std::string row = kRow.substr(0, kRow.rfind(','));
  EXPECT_NE(parse_error(header + "\n" + row + "\n").find("missing required column 'gamma3'"),
            std::string::npos);
}

TEST(LiftData, DuplicateNameIsCaseInsensitive) {
  std::string second = kRow;
  second.replace(0, 4, "LIFT");
  const std::string e = parse_error(kHeader + "\n" + kRow + "\n" + second + "\n");
  EXPECT_NE(e.find("lifts.csv:3:"), std::string::npos) << e;
  EXPECT_NE(e.find("duplicate lift name 'LIFT' (first on line 2)"), std::string::npos) << e;
}

TEST(LiftData, NonNumericCellNamesLineAndColumn) {
  std::string row = kRow;
  row.replace(row.find("3e7"), 3, "abc");
  const std::string e = parse_error(kHeader + "\n" + row + "\n");
  EXPECT_NE(e.find("lifts.csv:2: column 'K' (field 12): cannot parse 'abc' as a number"), std::string::npos)
      << e;
}

TEST(LiftData, NanAndInfAreRejected) {
  for (const char* bad : {"nan", "inf", "-inf", "1e999"}) {
    std::string row = kRow;
    row.replace(row.find("4.77e9"), 6, bad);
    const std::string e = parse_error(kHeader + "\n" + row + "\n");
    EXPECT_NE(e.find("column 'Cs'"), std::string::npos) << bad << ": " << e;
    EXPECT_NE(e.find("not a finite number"), std::string::npos) << bad << ": " << e;
  }
}

TEST(LiftData, NonPositiveValuesNameTheColumn) {
  for (const auto& [from, to, column] :
       {std::tuple<std::string, std::string, std::string>{"2.07", "-2.07", "R"}, {"1.5e9", "0", "C"}}) {
    std::string row = kRow;
    row.replace(row.find(from), from.size(), to);
    const std::string e = parse_error(kHeader + "\n" + row + "\n");
    EXPECT_NE(e.find("lifts.csv:2: column '" + column + "'"), std::string::npos) << e;
    EXPECT_NE(e.find("must be > 0"), std::string::npos) << e;
  }
}

TEST(LiftData, EmptyCellWrongFieldCountAndEmptyFile) {
  std::string row = kRow;
  row.replace(row.find(",71,"), 4, ",,");
  EXPECT_NE(parse_error(kHeader + "\n" + row + "\n").find("column 'L' (field 3): empty cell"),
            std::string::npos);
  EXPECT_NE(parse_error(kHeader + "\n" + kRow + ",1\n").find("20 fields, the header has 19"),
            std::string::npos);
  EXPECT_NE(parse_error("# only a comment\n").find("no header row"), std::string::npos);
  EXPECT_NE(parse_error(kHeader + "\n").find("no lift rows"), std::string::npos);
}

TEST(LiftData, MissingFileAndUnknownLift) {
  try {
    read_lift_table("/nonexistent/lifts.csv");
    FAIL();
  } catch (const LiftDataError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/lifts.csv: cannot open"), std::string::npos);
  }
  try {
    read_lift_table("/tmp");
    FAIL();
  } catch (const LiftDataError& e) {
    EXPECT_NE(std::string(e.what()).find("it is a directory"), std::string::npos);
  }
  EXPECT_THROW(test::bundled_lifts().find("Atlantis"), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
