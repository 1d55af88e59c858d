#include "liftdyn/io/lift_data.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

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

TEST(LiftData, PublishedValueByKeyIsEmptyOrRequiredWithTheLiftNamed) {
  std::istringstream in(kHeader + ",pub_a_cr,pub_n\n" + kRow + ",18.7,\n");
  const LiftRecord record = parse_lift_table(in, "x.csv").lifts.at(0);
  EXPECT_EQ(record.published_value("a_cr"), std::optional<double>(18.7));
  EXPECT_EQ(record.published_value("n"), std::nullopt);  // an empty cell is no value
  EXPECT_EQ(record.required_published_value("a_cr"), 18.7);
  try {
    record.required_published_value("a_prime");
    ADD_FAILURE() << "no pub_a_prime column was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "lift " + record.parameters.name + ": no pub_a_prime column");
  }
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
  try {
    read_lift_table("");
    FAIL() << "an empty path must not fall back to any file";
  } catch (const LiftDataError& e) {
    EXPECT_EQ(std::string(e.what()), "the lifts file name is empty");
  }
}

LiftTable parse(const std::string& csv, const LiftReadLimits& limits = {}) {
  std::istringstream in(csv);
  return parse_lift_table(in, "lifts.csv", limits);
}

std::string with_cell(const std::string& from, const std::string& to) {
  std::string row = kRow;
  row.replace(row.find(from), from.size(), to);
  return kHeader + "\n" + row + "\n";
}

TEST(LiftData, EveryLineEndingConventionAndAByteOrderMark) {
  const std::string second = "Other" + kRow.substr(4);
  for (const std::string eol : {"\n", "\r\n", "\r"}) {
    const std::string csv = "# comment" + eol + kHeader + eol + kRow + eol + eol + second;  // no final EOL
    for (const std::string& text : {csv, "\xEF\xBB\xBF" + csv}) {
      const LiftTable table = parse(text);
      ASSERT_EQ(table.lifts.size(), 2u) << "eol " << eol.size();
      EXPECT_EQ(table.lifts[0].parameters.name, "Lift");
      EXPECT_EQ(table.lifts[0].line, 3);
      EXPECT_EQ(table.lifts[1].line, 5);
      EXPECT_EQ(table.lifts[1].parameters.gamma3, 0.0);
    }
  }
  // Mixed endings, a CR at the very end of a block boundary handled like any other.
  const LiftTable mixed = parse(kHeader + "\r\n" + kRow + "\r" + second + "\n");
  EXPECT_EQ(mixed.lifts.size(), 2u);
}

TEST(LiftData, SubnormalValuesAreFiniteNumbers) {
  for (const char* tiny : {"1e-310", "4.9e-324", "2.5e-308"}) {
    const LiftTable damping = parse(with_cell(",0,0,0", std::string(",") + tiny + "," + tiny + "," + tiny));
    EXPECT_GT(damping.lifts[0].parameters.gamma1, 0.0) << tiny;
    EXPECT_LT(damping.lifts[0].parameters.gamma3, 3e-308) << tiny;
    std::istringstream in(kHeader + ",pub_a_cr\n" + kRow + "," + tiny + "\n");
    EXPECT_GT(parse_lift_table(in, "x").lifts[0].published.at("a_cr"), 0.0) << tiny;
  }
}

TEST(LiftData, NumbersAreDecimalOnly) {
  EXPECT_EQ(parse(with_cell("2.07", "+2.07")).lifts[0].parameters.R, 2.07);
  EXPECT_EQ(parse(with_cell("2.07", "2.")).lifts[0].parameters.R, 2.0);
  EXPECT_EQ(parse(with_cell("2.07", ".5e1")).lifts[0].parameters.R, 5.0);
  const std::string hex = parse_error(with_cell("2.07", "0x1p1"));
  EXPECT_NE(hex.find("column 'R' (field 14): '0x1p1' is a hexadecimal number; write it in decimal"),
            std::string::npos)
      << hex;
  EXPECT_NE(parse_error(with_cell("2.07", "1e309")).find("'1e309' is not a finite number"),
            std::string::npos);
  EXPECT_NE(parse_error(with_cell("2.07", "1e-400")).find("below the smallest positive double"),
            std::string::npos);
  for (const char* bad : {"1e", "e5", "1.2.3", "--1", "1e+", "."}) {
    EXPECT_NE(parse_error(with_cell("2.07", bad)).find("cannot parse"), std::string::npos) << bad;
  }
}

TEST(LiftData, NamesArePrintableWithoutSeparatorsAndControlBytesAreEscaped) {
  EXPECT_EQ(parse(with_cell("Lift", "Three-Gorges_2.0+")).lifts[0].parameters.name, "Three-Gorges_2.0+");
  const std::string e = parse_error(with_cell("Lift", "Li\x1b[31mft"));
  EXPECT_NE(e.find("column 'name' (field 1): lift name 'Li\\x1B[31mft' contains '\\x1B'"), std::string::npos)
      << e;
  EXPECT_EQ(e.find('\x1b'), std::string::npos);
  for (const char* bad : {"a;b", "a/b", "a b", "a\tb"}) {
    EXPECT_NE(parse_error(with_cell("Lift", bad)).find("lift name"), std::string::npos) << bad;
  }
  EXPECT_NE(parse_error(with_cell("Lift", std::string(kMaxLiftNameLength + 1, 'x'))).find("longer than 64"),
            std::string::npos);
  const std::string nul = parse_error(with_cell("3e7", std::string("3e7\0", 4)));
  EXPECT_NE(nul.find("cannot parse '3e7\\x00' as a number"), std::string::npos) << nul;
  EXPECT_EQ(escape_for_message("a\r\\b\xff"), "a\\x0D\\x5Cb\\xFF");
}

TEST(LiftData, LineAndFileLimitsAreEnforcedBeforeStoring) {
  LiftReadLimits limits;
  limits.line_bytes = 200;
  const std::string long_line = parse_error(kHeader + "\n# " + std::string(1000, 'x') + "\n" + kRow + "\n");
  EXPECT_EQ(long_line, "");  // 1000 < the default limit
  try {
    parse(kHeader + "\n# " + std::string(1000, 'x') + "\n" + kRow + "\n", limits);
    FAIL();
  } catch (const LiftDataError& e) {
    EXPECT_EQ(std::string(e.what()), "lifts.csv:2: the line is longer than the limit of 200 bytes");
  }
  limits = {};
  limits.file_bytes = 100'000;
  try {
    parse(kHeader + "\n" + std::string(200'000, '\n') + kRow + "\n", limits);
    FAIL();
  } catch (const LiftDataError& e) {
    EXPECT_EQ(std::string(e.what()), "lifts.csv: the file is larger than the limit of 100000 bytes");
  }
  // No terminator at all (like /dev/zero): refused at the line limit.
  EXPECT_NE(parse_error(std::string(kMaxLiftsLineBytes + 1, '\0')).find("lifts.csv:1: the line is longer"),
            std::string::npos);
}

TEST(LiftData, QuotesFollowRfc4180) {
  EXPECT_EQ(parse(kHeader + ",source\n" + kRow + ", \"say \"\"hi\"\"\" \n").lifts[0].source, "say \"hi\"");
  EXPECT_NE(parse_error(kHeader + ",source\n" + kRow + ",ab\"c\n").find("a quote inside an unquoted field"),
            std::string::npos);
  EXPECT_NE(parse_error(kHeader + ",source\n" + kRow + ",\"ab\"c\n").find("text after the closing quote"),
            std::string::npos);
  EXPECT_NE(parse_error(kHeader + ",source\n" + kRow + ",\"abc\n").find("unterminated quoted field"),
            std::string::npos);
}

}  // namespace
}  // namespace liftdyn
