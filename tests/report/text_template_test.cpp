#include "liftdyn/report/text_template.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace liftdyn::report {
namespace {

TEST(TextTemplate, FillsEveryPlaceholder) {
  EXPECT_EQ(fill_template("a = {{a}} m, {{b.c_1}} and {{a}} again\n", {{"a", "18.02"}, {"b.c_1", "x"}}, "t"),
            "a = 18.02 m, x and 18.02 again\n");
  EXPECT_EQ(fill_template("no placeholder { } }}", {}, "t"), "no placeholder { } }}");
}

TEST(TextTemplate, MissingValueNamesPlaceholderAndLine) {
  try {
    fill_template("line 1\nline 2 {{a_cr}}\n", {}, "docs/report/x.md.in");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "docs/report/x.md.in:2: placeholder 'a_cr' has no value");
  }
}

TEST(TextTemplate, UnusedValueIsAnError) {
  try {
    fill_template("{{a}}", {{"a", "1"}, {"stale", "2"}}, "t");
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "t: value 'stale' is not used by the template");
  }
}

TEST(TextTemplate, MalformedPlaceholderIsAnError) {
  for (const char* text : {"{{unclosed", "{{}}", "{{a b}}", "x\n{{a-b}}"}) {
    EXPECT_THROW(fill_template(text, {{"a", "1"}}, "t"), std::invalid_argument) << text;
  }
}

}  // namespace
}  // namespace liftdyn::report
