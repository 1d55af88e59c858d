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
  EXPECT_EQ(error_of("t,L\n0,7\n1,-1\n"), "p.csv line 3: L must be a finite number > 0, got '-1'");
  EXPECT_EQ(error_of("t,L\n0,7\n0,6\n"), "p.csv line 3: t must increase, got 0 after 0");
  EXPECT_EQ(error_of("t,L\n0,7\nx,6\n"), "p.csv line 3: t must be a finite number, got 'x'");
  EXPECT_EQ(error_of("time,L\n"), "p.csv line 1: expected the header 't,L', got 'time,L'");
  EXPECT_EQ(error_of("t,L\n0,7,1\n"), "p.csv line 2: expected two comma-separated fields t,L, got '0,7,1'");
  EXPECT_EQ(error_of("t,L\n0,1e999\n"), "p.csv line 2: L must be a finite number > 0, got '1e999'");
  EXPECT_EQ(error_of("t,L\n0,7\n"), "p.csv: need at least 2 rows (t, L), got 1");
  EXPECT_EQ(error_of(""), "p.csv: no header row 't,L'");
  EXPECT_EQ(error_of("t,L\n0,\x1b[31m\n"), "p.csv line 2: L must be a finite number > 0, got '\\x1b[31m'");
}

TEST(LengthProfileFile, MissingFile) {
  EXPECT_THROW(read_length_profile("/nonexistent/profile.csv"), std::invalid_argument);
  EXPECT_THROW(read_length_profile(""), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn
