// Tests of the field tables of results (include/liftdyn/field_table.hpp): the generic helpers on a
// table defined here, and the shape every table of the engine keeps (names unique and of the output
// convention, a unit string for every field).
#include "liftdyn/field_table.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <string>

#include "liftdyn/crane/model_response.hpp"
#include "liftdyn/crane/studies.hpp"
#include "liftdyn/report/batch.hpp"
#include "liftdyn/shiplift/coefficient_search.hpp"
#include "liftdyn/shiplift/critical_distance.hpp"
#include "liftdyn/shiplift/global_sensitivity.hpp"
#include "liftdyn/shiplift/hd_design.hpp"
#include "liftdyn/shiplift/root_locus.hpp"
#include "liftdyn/shiplift/sensitivity.hpp"
#include "liftdyn/shiplift/stability.hpp"
#include "liftdyn/shiplift/sweep.hpp"

namespace liftdyn {
namespace {

struct Probe {
  double length = 0.0;
  std::optional<double> ratio;
  std::string label;
};

}  // namespace

template <>
const FieldTable<Probe>& field_table<Probe>() {
  static const FieldTable<Probe> table = {
      {"length", "m", [](const Probe& p) { return field_number(p.length); }},
      {"ratio", "-", [](const Probe& p) { return field_number(p.ratio); }, 1e-9},
      {"label", "", [](const Probe& p) -> FieldValue { return p.label; }},
  };
  return table;
}

namespace {

TEST(FieldTable, FieldNumberMapsNonFiniteAndEmptyToNothing) {
  EXPECT_EQ(field_number(2.5), FieldValue(2.5));
  EXPECT_EQ(field_number(std::optional<double>(-1.0)), FieldValue(-1.0));
  EXPECT_EQ(field_number(std::numeric_limits<double>::infinity()), FieldValue());
  EXPECT_EQ(field_number(std::numeric_limits<double>::quiet_NaN()), FieldValue());
  EXPECT_EQ(field_number(std::optional<double>()), FieldValue());
  EXPECT_EQ(field_number(std::optional<double>(-std::numeric_limits<double>::infinity())), FieldValue());
}

TEST(FieldTable, ValuesFollowTheTableOrderAndReadTheMembers) {
  Probe p;
  p.length = 3.0;
  p.label = "x";
  const std::vector<FieldValue> values = field_values(p);
  ASSERT_EQ(values.size(), 3u);
  EXPECT_EQ(values[0], FieldValue(3.0));
  EXPECT_EQ(values[1], FieldValue());  // no ratio
  EXPECT_EQ(values[2], FieldValue(std::string("x")));
  p.ratio = 0.25;
  EXPECT_EQ(field_values(p)[1], FieldValue(0.25));
}

TEST(FieldTable, FindFieldByNameOrLogicError) {
  EXPECT_STREQ(find_field<Probe>("ratio").unit, "-");
  EXPECT_EQ(find_field<Probe>("ratio").resolution, 1e-9);
  EXPECT_THROW(find_field<Probe>("width"), std::logic_error);
}

// The output convention of docs/cli.md: lower-case letters, digits and '_' (a parameter's own name such
// as K, R or J1 keeps its case), each name once per table, a unit string for every field ("" allowed
// only for texts, flags, counts and statuses).
template <class T>
void expect_well_formed(const char* what) {
  std::set<std::string> names;
  ASSERT_FALSE(field_table<T>().empty()) << what;
  for (const Field<T>& field : field_table<T>()) {
    ASSERT_NE(field.name, nullptr) << what;
    ASSERT_NE(field.unit, nullptr) << what << "." << field.name;
    ASSERT_NE(field.get, nullptr) << what << "." << field.name;
    EXPECT_TRUE(names.insert(field.name).second) << what << ": " << field.name << " twice";
    for (const char c : std::string(field.name))
      EXPECT_TRUE(std::isalnum(static_cast<unsigned char>(c)) || c == '_') << what << "." << field.name;
    EXPECT_GE(field.resolution, 0.0) << what << "." << field.name;
  }
}

TEST(FieldTable, EveryTableOfTheEngineIsWellFormed) {
  expect_well_formed<BatchRow>("BatchRow");
  expect_well_formed<SweepRow>("SweepRow");
  expect_well_formed<ParameterSensitivity>("ParameterSensitivity");
  expect_well_formed<SensitivityReport>("SensitivityReport");
  expect_well_formed<Mode>("Mode");
  expect_well_formed<HurwitzDeterminant>("HurwitzDeterminant");
  expect_well_formed<StabilityReport>("StabilityReport");
  expect_well_formed<CriticalDistance>("CriticalDistance");
  expect_well_formed<CoefficientMinimum>("CoefficientMinimum");
  expect_well_formed<B14RootCheck>("B14RootCheck");
  expect_well_formed<HdBox>("HdBox");
  expect_well_formed<HdVariableKkt>("HdVariableKkt");
  expect_well_formed<HdOptimum>("HdOptimum");
  expect_well_formed<UncertaintyStatistic>("UncertaintyStatistic");
  expect_well_formed<HistogramBin>("HistogramBin");
  expect_well_formed<SobolIndexRow>("SobolIndexRow");
  expect_well_formed<RootLocusCrossing>("RootLocusCrossing");
  expect_well_formed<crane::MotionPoint>("MotionPoint");
  expect_well_formed<crane::ControlStage>("ControlStage");
  expect_well_formed<crane::ManoeuvreSummary>("ManoeuvreSummary");
  expect_well_formed<crane::ConstantsRow>("ConstantsRow");
  expect_well_formed<crane::ModelResponse>("ModelResponse");
  expect_well_formed<crane::OptimalControl>("OptimalControl");
}

}  // namespace
}  // namespace liftdyn
