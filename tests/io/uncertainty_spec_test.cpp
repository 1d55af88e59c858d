#include "liftdyn/io/uncertainty_spec.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace liftdyn {
namespace {

const char* kHeader = "parameter,distribution,p1,p2,p3,lower,upper\n";

std::vector<UncertainInput> parse(const std::string& body) {
  std::istringstream in(std::string("# comment\n") + kHeader + body);
  return parse_uncertainty_spec(in, "spec.csv");
}

std::string error_of(const std::string& body) {
  try {
    parse(body);
  } catch (const UncertaintySpecError& e) {
    return e.what();
  }
  return "no error";
}

TEST(UncertaintySpec, ReadsTheBundledExample) {
  const auto inputs = read_uncertainty_spec(std::string(LIFTDYN_DATA_DIR) + "/uncertainty_example.csv");
  ASSERT_EQ(inputs.size(), 10u);
  EXPECT_STREQ(model_input_name(inputs[0].input), "a0");
  EXPECT_EQ(inputs[2].distribution.kind(), numerics::DistributionKind::kLognormal);
  EXPECT_DOUBLE_EQ(inputs[7].distribution.lower(), 2.2);  // h truncated to [2.2, 2.8]
  EXPECT_DOUBLE_EQ(inputs[7].distribution.upper(), 2.8);
}

TEST(UncertaintySpec, EveryDistributionAndTruncation) {
  const auto inputs =
      parse("K,normal,3e7,1e6,,,\nC,lognormal,1.5e9,0.1,,,\nR,uniform,2,2.1,,,\nt1,triangular,1,2,3,1.5,\n");
  ASSERT_EQ(inputs.size(), 4u);
  EXPECT_EQ(inputs[3].distribution.kind(), numerics::DistributionKind::kTriangular);
  EXPECT_DOUBLE_EQ(inputs[3].distribution.lower(), 1.5);
  EXPECT_DOUBLE_EQ(inputs[3].distribution.upper(), 3.0);
}

TEST(UncertaintySpec, ErrorsNameLineAndColumn) {
  EXPECT_EQ(error_of("K,normal,3e7,-1,,,\n"),
            "spec.csv:3: column 'p2' (field 4): normal: sd must be finite and > 0, got -1");
  EXPECT_EQ(error_of("Q,normal,1,1,,,\n"),
            "spec.csv:3: column 'parameter' (field 1): 'Q' is not a numeric column of the lifts file");
  EXPECT_EQ(error_of("K,normal,3e7,1e6,,,\nK,uniform,1,2,,,\n"),
            "spec.csv:4: column 'parameter' (field 1): 'K' is already given on line 3");
  EXPECT_EQ(error_of("K,gauss,1,2,,,\n"),
            "spec.csv:3: column 'distribution' (field 2): unknown distribution 'gauss' (expected normal, "
            "lognormal, uniform or triangular)");
  EXPECT_EQ(error_of("K,normal,abc,1,,,\n"),
            "spec.csv:3: column 'p1' (field 3): cannot parse 'abc' as a number");
  EXPECT_EQ(error_of("K,normal,1,1,5,,\n"), "spec.csv:3: column 'p3' (field 5): must be empty for normal");
  EXPECT_EQ(error_of("K,normal,1,1,,\n"), "spec.csv:3: 6 fields, the header has 7");
  EXPECT_EQ(error_of("K,uniform,1,2,,3,4\n").rfind("spec.csv:3: column 'lower' (field 6): ", 0), 0u);
  EXPECT_EQ(error_of("K,uniform,1,2,,2,1\n"),
            "spec.csv:3: column 'upper' (field 7): upper must be > lower, got lower = 2, upper = 1");
  std::istringstream no_rows(kHeader);
  EXPECT_THROW(parse_uncertainty_spec(no_rows, "x"), UncertaintySpecError);
  std::istringstream bad_header("parameter,dist\n");
  EXPECT_THROW(parse_uncertainty_spec(bad_header, "x"), UncertaintySpecError);
  EXPECT_THROW(read_uncertainty_spec("/nonexistent/spec.csv"), UncertaintySpecError);
}

// The lifts reader's rules hold here too (one grammar for every reader).
TEST(UncertaintySpec, ByteOrderMarkAndLineEndingsAsTheLiftsFile) {
  std::istringstream in(std::string("\xEF\xBB\xBF") + kHeader +
                        "K,lognormal,3.0e7,0.05,,,\r\nC,normal,1e6,1e5,,,\r");
  const auto inputs = parse_uncertainty_spec(in, "spec.csv");
  ASSERT_EQ(inputs.size(), 2u);
  EXPECT_EQ(inputs[1].distribution.kind(), numerics::DistributionKind::kNormal);
}

TEST(UncertaintySpec, OneNumberGrammarWithTheLiftsFile) {
  EXPECT_EQ(error_of("K,normal,0x1p24,1,,,\n"),
            "spec.csv:3: column 'p1' (field 3): '0x1p24' is a hexadecimal number; write it in decimal");
  EXPECT_EQ(
      error_of("K,normal,1e309,1,,,\n"),
      "spec.csv:3: column 'p1' (field 3): '1e309' is not a finite number (the largest double is 1.797e308)");
  EXPECT_EQ(error_of("K,normal,nan,1,,,\n"),
            "spec.csv:3: column 'p1' (field 3): 'nan' is not a finite number");
}

TEST(UncertaintySpec, ControlBytesAreEscaped) {
  EXPECT_EQ(error_of("K,gau\x1b[2Jss,1,2,,,\n"),
            "spec.csv:3: column 'distribution' (field 2): unknown distribution 'gau\\x1B[2Jss' (expected "
            "normal, lognormal, uniform or triangular)");
  EXPECT_EQ(error_of("K\x07,normal,1,1,,,\n"),
            "spec.csv:3: column 'parameter' (field 1): 'K\\x07' is not a numeric column of the lifts file");
  EXPECT_EQ(error_of("K,normal,1\x1b,1,,,\n"),
            "spec.csv:3: column 'p1' (field 3): cannot parse '1\\x1B' as a number");
}

TEST(UncertaintySpec, NoProbabilityWhereTheInputIsValid) {
  // K must be > 0: uniform on [-5, -1] leaves nothing once truncated there; the row says so.
  EXPECT_EQ(error_of("K,uniform,-5,-1,,,\n"),
            "spec.csv:3: column 'distribution' (field 2): uniform(-5, -1) has no probability where K is "
            "valid (> 0)");
  // t2 may be 0: uniform on [-1, 0] keeps only a point of zero probability.
  EXPECT_NE(error_of("t2,uniform,-1,0,,,\n").find("where t2 is valid (>= 0)"), std::string::npos);
  EXPECT_EQ(error_of("t2,uniform,-1,1,,,\n"), "no error");
  // The user's own truncation counts too: a normal K cut to [-5, -1] has nothing left above 0.
  EXPECT_NE(error_of("K,normal,1,1,,-5,-1\n").find("where K is valid (> 0)"), std::string::npos);
}

TEST(UncertaintySpec, LineAndFileLimits) {
  std::istringstream long_line(kHeader + std::string("# ") + std::string(70'000, 'x') + "\n");
  try {
    parse_uncertainty_spec(long_line, "spec.csv");
    ADD_FAILURE() << "no error";
  } catch (const UncertaintySpecError& e) {
    EXPECT_STREQ(e.what(), "spec.csv:2: the line is longer than the limit of 65536 bytes");
  }
  std::string big = kHeader;
  while (big.size() <= kMaxSpecFileBytes) big += "# " + std::string(1000, 'x') + "\n";
  std::istringstream too_big(big);
  try {
    parse_uncertainty_spec(too_big, "spec.csv");
    ADD_FAILURE() << "no error";
  } catch (const UncertaintySpecError& e) {
    EXPECT_STREQ(e.what(), "spec.csv: the file is larger than the limit of 1048576 bytes");
  }
  EXPECT_THROW(read_uncertainty_spec(""), UncertaintySpecError);
}

}  // namespace
}  // namespace liftdyn
