// Tests of the one vocabulary of names (include/liftdyn/enum_names.hpp) over every enum of the engine.
#include "liftdyn/enum_names.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <string_view>

#include "liftdyn/crane/time_optimal.hpp"
#include "liftdyn/liftdyn.hpp"
#include "liftdyn/numerics/distributions.hpp"
#include "liftdyn/numerics/sobol.hpp"
#include "liftdyn/shiplift/uncertainty.hpp"

namespace liftdyn {
namespace {

// The spelling convention: lower-case words of letters and digits joined by single hyphens, starting with
// a letter ("unstable-at-maximum", "eq12", "appendix-a").
bool is_kebab_case(std::string_view name) {
  if (name.empty() || !(name.front() >= 'a' && name.front() <= 'z') || name.back() == '-') return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool word = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9');
    if (!word && !(c == '-' && name[i - 1] != '-')) return false;
  }
  return true;
}

TEST(EnumNames, KebabCaseConventionIsCheckedExactly) {
  for (const char* good : {"found", "unstable-at-maximum", "eq12", "appendix-a", "q1"})
    EXPECT_TRUE(is_kebab_case(good)) << good;
  for (const char* bad : {"", "no_crossing", "Found", "-a", "a-", "a--b", "1a", "a b"})
    EXPECT_FALSE(is_kebab_case(bad)) << bad;
}

template <class E>
void expect_complete_table() {
  std::set<std::string> names;
  std::set<int> values;
  for (const auto& [value, name] : EnumNames<E>::kEntries) {
    EXPECT_TRUE(is_kebab_case(name)) << EnumNames<E>::kWhat << ": '" << name << "'";
    EXPECT_TRUE(names.insert(name).second) << "duplicate name " << name;
    EXPECT_TRUE(values.insert(static_cast<int>(value)).second) << "duplicate value for " << name;
    EXPECT_STREQ(enum_name(value), name);
    EXPECT_EQ(parse_enum<E>(name), value);
  }
  // Every enumerator is in the table: they are numbered 0 .. n-1, so n distinct values 0 .. n-1.
  EXPECT_EQ(*values.begin(), 0) << EnumNames<E>::kWhat;
  EXPECT_EQ(*values.rbegin(), static_cast<int>(values.size()) - 1) << EnumNames<E>::kWhat;
  EXPECT_FALSE(find_enum<E>("no-such-name").has_value());
}

TEST(EnumNames, EveryTableIsCompleteUniqueAndFollowsTheConvention) {
  expect_complete_table<numerics::IntegrationStatus>();
  expect_complete_table<numerics::RootStatus>();
  expect_complete_table<numerics::SearchStatus>();
  expect_complete_table<numerics::ShootingStatus>();
  expect_complete_table<Dof>();
  expect_complete_table<ModelVariant>();
  expect_complete_table<Verdict>();
  expect_complete_table<CriticalStatus>();
  expect_complete_table<IntegratorKind>();
  expect_complete_table<CvodeMethod>();
  expect_complete_table<RunVerdict>();
  expect_complete_table<BisectionStatus>();
  expect_complete_table<HdCriterion>();
  expect_complete_table<crane::Task>();
  expect_complete_table<crane::Method>();
  expect_complete_table<crane::Shaper>();
  expect_complete_table<crane::StageSolveStatus>();
  expect_complete_table<crane::TimeOptimalStatus>();
  expect_complete_table<crane::BoundaryConditioning>();
  expect_complete_table<numerics::SobolStatus>();
  expect_complete_table<numerics::DistributionKind>();
  expect_complete_table<UncertaintyCriterion>();
}

TEST(EnumNames, SpellingsThatReachOutputs) {
  EXPECT_STREQ(enum_name(CriticalStatus::kNoCrossing), "no-crossing");
  EXPECT_STREQ(enum_name(CriticalStatus::kUnstableAtMaximum), "unstable-at-maximum");
  EXPECT_STREQ(enum_name(numerics::SearchStatus::kEvaluationLimit), "evaluation-limit");
  EXPECT_STREQ(enum_name(ModelVariant::kAppendixA), "appendix-a");
  EXPECT_STREQ(enum_name(numerics::RootStatus::kNoSignChange), "no-sign-change");
}

TEST(EnumNames, ParseErrorNamesWhatAndTheChoices) {
  try {
    parse_enum<IntegratorKind>("euler");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown integrator 'euler': expected rk45, cvode or exact");
  }
  EXPECT_EQ(enum_choices<crane::Task>(), "brake or accelerate");
}

TEST(EnumNames, AListIsParsedInOrderAndItsFirstUnknownNameRefused) {
  EXPECT_EQ(
      parse_enum_list<ModelVariant>({"appendix-a", "eq12", "appendix-a"}),
      (std::vector<ModelVariant>{ModelVariant::kAppendixA, ModelVariant::kEq12, ModelVariant::kAppendixA}));
  EXPECT_TRUE(parse_enum_list<ModelVariant>({}).empty());
  try {
    parse_enum_list<ModelVariant>({"eq12", "eq13", "eq14"});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown model 'eq13': expected eq12 or appendix-a");
  }
}

// The words of the option lists (CLI::IsMember) and of the spec file come from the tables.
TEST(EnumNames, NameListsAndTheSpellingsOfOptionsAndFiles) {
  EXPECT_EQ(enum_choices<ModelVariant>(), "eq12 or appendix-a");
  EXPECT_EQ(enum_choices<CriticalMethod>(), "eq18, static, eigen or time");
  EXPECT_EQ(enum_choices<UncertaintyCriterion>(), "static, eigen or eq18");
  EXPECT_EQ(enum_choices<numerics::DistributionKind>(), "normal, lognormal, uniform or triangular");
  EXPECT_EQ(parse_enum<UncertaintyCriterion>("eigen"), UncertaintyCriterion::kEigen);
  EXPECT_STREQ(enum_name(numerics::DistributionKind::kLognormal), "lognormal");
}

TEST(EnumNames, OptionNamesAsEachFrontEndSpellsThem) {
  EXPECT_EQ(option_name("hoist_speed", OptionSpelling::kKeyword), "hoist_speed");
  EXPECT_EQ(option_name("hoist_speed", OptionSpelling::kFlag), "--hoist-speed");
  EXPECT_EQ(option_name("u_max", OptionSpelling::kFlag), "--u-max");
  EXPECT_EQ(option_name("T", OptionSpelling::kFlag), "--T");
  EXPECT_EQ(option_name("error_max", OptionSpelling::kKeyword), "error_max");
}

}  // namespace
}  // namespace liftdyn
