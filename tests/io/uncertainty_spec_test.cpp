#include "liftdyn/io/uncertainty_spec.hpp"

#include <gtest/gtest.h>

#include <sstream>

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

}  // namespace
}  // namespace liftdyn
