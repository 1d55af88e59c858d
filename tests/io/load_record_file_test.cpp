#include "liftdyn/io/load_record_file.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>

#include "liftdyn/shiplift/synthetic_accelerogram.hpp"

namespace liftdyn {
namespace {

LoadRecord parse(const std::string& text) {
  std::istringstream in(text);
  return parse_load_record(in, "quake.csv");
}

void expect_error(const std::string& text, const std::string& fragment) {
  try {
    parse(text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(LoadRecordFile, ReadsCommentsHeaderAndRows) {
  const LoadRecord r = parse("# synthetic\n\nt,value\r\n0,0\n 0.01 , -1.5e-2\n0.02,\"3\"\n");
  EXPECT_EQ(r.t, (std::vector<double>{0.0, 0.01, 0.02}));
  EXPECT_EQ(r.value, (std::vector<double>{0.0, -0.015, 3.0}));
}

TEST(LoadRecordFile, BadRecordsNameTheLine) {
  expect_error("t,value\n0,0\n0.1,0\n0.1,1\n", "quake.csv:4: t must increase, got 0.1 after 0.1");
  expect_error("t,value\n0,0\n0.2,0\n0.1,1\n", "quake.csv:4: t must increase, got 0.1 after 0.2");
  expect_error("t,value\n0,0\n# a comment\n0.1,nan\n", "quake.csv:4: value:");
  expect_error("t,value\n0,0\n0.1,inf\n", "quake.csv:3: value:");
  expect_error("t,value\n0,0\n0.1,1e999\n", "quake.csv:3: value:");
  expect_error("t,value\n0,0\n0.1,0\n0.2,0\n0.3,0\n5,0\n", "quake.csv:6: gap: the step 4.7 s");
  expect_error("t,value\n0,0\n", "quake.csv: need at least 2 samples");
  expect_error("t,value\n", "quake.csv: need at least 2 samples");
  expect_error("0,0\n0.1,0\n", "quake.csv:1: expected the header 't,value'");
  expect_error("t,value\n0,0,0\n", "quake.csv:2: expected two comma-separated fields");
  expect_error("", "quake.csv: no header row");
  EXPECT_THROW(read_load_record("/nonexistent/quake.csv"), std::invalid_argument);
  EXPECT_THROW(read_load_record("/tmp"), std::invalid_argument);
}

TEST(LoadRecordFile, ReadsTheBundledSyntheticAccelerogram) {
  const LoadRecord r = read_load_record(LIFTDYN_DATA_DIR "/synthetic_accelerogram.csv");
  EXPECT_EQ(r.t.size(), 4001u);
  EXPECT_EQ(r.t.back(), 40.0);
  EXPECT_FALSE(record_problem(r));
  const LoadRecord generated = synthetic_accelerogram(SyntheticAccelerogramOptions{});
  EXPECT_EQ(r.t, generated.t);  // printed round-trip: the library's record exactly
  EXPECT_EQ(r.value, generated.value);
}

}  // namespace
}  // namespace liftdyn
