// Tests of length_profile_file.hpp: a valid file, and each bad line named with its number.
#include "liftdyn/io/length_profile_file.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

namespace liftdyn {
namespace {

std::string error_of(const std::string& text) {
  std::istringstream in(text);
  try {
    parse_length_profile(in, "p.csv");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(LengthProfileFile, ParsesCommentsBlanksAndSpaces) {
  std::istringstream in("\xEF\xBB\xBF# hoisting\n t , L \r\n0,7\n\n 2.5 , 6.0\r\n");
  const crane::LengthProfile p = parse_length_profile(in, "p.csv");
  EXPECT_DOUBLE_EQ(p.length(1.25), 6.5);
}

TEST(LengthProfileFile, ErrorsNameTheLine) {
  EXPECT_EQ(error_of("t,L\n0,7\n1,-1\n"), "p.csv:3: L must be > 0, got -1");
  EXPECT_EQ(error_of("t,L\n0,7\n0,6\n"), "p.csv:3: t must increase, got 0 after 0");
  EXPECT_EQ(error_of("t,L\n0,7\nx,6\n"), "p.csv:3: t: cannot parse 'x' as a number");
  EXPECT_EQ(error_of("time,L\n"), "p.csv:1: expected the header 't,L', got 'time,L'");
  EXPECT_EQ(error_of("t,L\n0,7,1\n"), "p.csv:2: expected two comma-separated fields t,L, got 3 in '0,7,1'");
  EXPECT_EQ(error_of("t,L\n0,1e999\n"),
            "p.csv:2: L: '1e999' is not a finite number (the largest double is 1.797e308)");
  EXPECT_EQ(error_of("t,L\n0,7\n"), "p.csv: need at least 2 rows (t, L), got 1");
  EXPECT_EQ(error_of(""), "p.csv: no header row 't,L'");
  EXPECT_EQ(error_of("t,L\n0,\x1b[31m\n"), "p.csv:2: L: cannot parse '\\x1B[31m' as a number");
}

// The lifts reader's grammar: no hexadecimal floats, inf or nan; quoted fields; CR line endings.
TEST(LengthProfileFile, OneNumberGrammarWithTheLiftsFile) {
  EXPECT_EQ(error_of("t,L\n0,0x1p3\n"), "p.csv:2: L: '0x1p3' is a hexadecimal number; write it in decimal");
  EXPECT_EQ(error_of("t,L\ninf,7\n"), "p.csv:2: t: 'inf' is not a finite number");
  std::istringstream in("t,L\r0,\"7\"\r2,5\r");
  EXPECT_DOUBLE_EQ(parse_length_profile(in, "p.csv").length(1.0), 6.0);
}

TEST(LengthProfileFile, LineAndFileLimits) {
  EXPECT_EQ(error_of("t,L\n0," + std::string(70'000, '7') + "\n"),
            "p.csv:2: the line is longer than the limit of 65536 bytes");
  std::string big = "t,L\n";
  while (big.size() <= kMaxProfileFileBytes) big += "# " + std::string(60'000, 'x') + "\n";
  EXPECT_EQ(error_of(big), "p.csv: the file is larger than the limit of 67108864 bytes");
}

TEST(LengthProfileFile, MissingFile) {
  EXPECT_THROW(read_length_profile("/nonexistent/profile.csv"), std::invalid_argument);
  EXPECT_THROW(read_length_profile(""), std::invalid_argument);
  EXPECT_THROW(read_length_profile("/tmp"), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
