#include "liftdyn/report/published_values.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>

#include "crane/paper2_tables.hpp"

namespace liftdyn::report {
namespace {

PublishedValues parse(const std::string& text) {
  std::istringstream in(text);
  return PublishedValues::parse(in, "f.csv");
}

TEST(PublishedValues, ParsesKeyPrintedAndSourceWithCommas) {
  const PublishedValues v = parse("# comment\nkey,printed,source\np1.x,0.02e7,paper 1, Eq. (20)\n");
  ASSERT_EQ(v.entries().size(), 1u);
  EXPECT_EQ(v.at("p1.x").printed, "0.02e7");
  EXPECT_EQ(v.value("p1.x"), 2e5);
  EXPECT_EQ(v.at("p1.x").source, "paper 1, Eq. (20)");
}

TEST(PublishedValues, BadInputNamesFileAndLine) {
  const auto message = [](const std::string& text) {
    try {
      parse(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_EQ(message("key,printed,source\na,1x,s\n"), "f.csv:2: '1x' is not a number");
  EXPECT_EQ(message("key,printed,source\na,1,s\na,2,s\n"), "f.csv:3: key 'a' appears twice");
  EXPECT_EQ(message("key,printed,source\na,1\n"), "f.csv:2: expected key,printed,source, got 'a,1'");
  EXPECT_EQ(message("k,v\n"), "f.csv:1: expected the header 'key,printed,source', got 'k,v'");
  EXPECT_EQ(message("# only a comment\n"), "f.csv: no header 'key,printed,source'");
  EXPECT_THROW(parse("key,printed,source\n").at("absent"), std::invalid_argument);
}

// The bundled file and the tests' copy of paper 2's tables (tests/crane/paper2_tables.hpp) hold the
// same 108 numbers.
TEST(PublishedValues, Paper2TablesAgreeWithTheTestsCopy) {
  const PublishedValues& v = bundled_published_values();
  const char* const speeds[] = {"0.8333", "1.05", "1.3333"};
  int checked = 0;
  for (int l = 0; l < 3; ++l) {
    for (int c = 0; c < 6; ++c) {
      for (int s = 0; s < 3; ++s) {
        EXPECT_EQ(
            v.value(fmt::format("p2.table1.L{:g}.C{}.V{}", crane::paper2::kLengths[l], c + 1, speeds[s])),
            crane::paper2::kTable1[l][c][s]);
        EXPECT_EQ(
            v.value(fmt::format("p2.table2.L{:g}.C{}.V{}", crane::paper2::kLengths[l], c + 1, speeds[s])),
            crane::paper2::kTable2[l][c][s]);
        checked += 2;
      }
    }
  }
  EXPECT_EQ(checked, 108);
}

TEST(PublishedValues, EveryEntryNamesItsPaper) {
  const PublishedValues& v = bundled_published_values();
  EXPECT_GT(v.entries().size(), 140u);
  for (const PublishedValue& e : v.entries()) {
    const std::string paper = e.key.substr(0, 3) == "p1." ? "paper 1" : "paper 2";
    EXPECT_EQ(e.source.rfind(paper, 0), 0u) << e.key << ": " << e.source;
  }
  EXPECT_EQ(v.value("p1.sec4.a_cr_damped"), 17.18);
  EXPECT_EQ(v.value("p1.sec4.a_cr_undamped"), 17.14);
}

}  // namespace
}  // namespace liftdyn::report
