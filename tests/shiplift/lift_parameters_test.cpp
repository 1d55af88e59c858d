#include "liftdyn/shiplift/lift_parameters.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

TEST(LiftParameters, BundledGouPitanIsValid) { EXPECT_NO_THROW(test::goupitan().validate()); }

TEST(LiftParameters, ErrorNamesFieldAndValue) {
  LiftParameters p = test::goupitan();
  p.K = -3e7;
  try {
    p.validate();
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("K must be > 0, got -3e+07"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("GouPitan2"), std::string::npos) << e.what();
  }
}

TEST(LiftParameters, RejectsEveryNonFiniteOrOutOfRangeField) {
  for (const char* field : {"a0", "L", "h", "m1", "m2", "J1", "J2", "J3", "Js", "Cs", "K", "C", "R"}) {
    LiftParameters p = test::goupitan();
    set_parameter_value(p, field, 0.0);
    EXPECT_THROW(p.validate(), std::invalid_argument) << field << " = 0";
    set_parameter_value(p, field, std::numeric_limits<double>::quiet_NaN());
    EXPECT_THROW(p.validate(), std::invalid_argument) << field << " = NaN";
  }
  for (const char* field : {"t1", "t2", "gamma1", "gamma2", "gamma3"}) {
    LiftParameters p = test::goupitan();
    set_parameter_value(p, field, 0.0);
    EXPECT_NO_THROW(p.validate()) << field << " = 0 is allowed";
    set_parameter_value(p, field, -1.0);
    EXPECT_THROW(p.validate(), std::invalid_argument) << field << " = -1";
    set_parameter_value(p, field, std::numeric_limits<double>::infinity());
    EXPECT_THROW(p.validate(), std::invalid_argument) << field << " = inf";
  }
  LiftParameters p = test::goupitan();
  p.d = -0.01;
  EXPECT_THROW(p.validate(), std::invalid_argument);
}

TEST(LiftParameters, UndampedZeroesOnlyTheGammas) {
  const LiftParameters p = test::goupitan();
  ASSERT_GT(p.gamma1, 0.0);
  const LiftParameters u = p.undamped();
  EXPECT_EQ(u.gamma1, 0.0);
  EXPECT_EQ(u.gamma2, 0.0);
  EXPECT_EQ(u.gamma3, 0.0);
  EXPECT_EQ(u.K, p.K);
  EXPECT_EQ(u.Cs, p.Cs);
}

TEST(LiftParameters, NamedAccessRoundTripsAndRejectsUnknownNames) {
  LiftParameters p = test::goupitan();
  EXPECT_EQ(parameter_value(p, "K"), p.K);
  set_parameter_value(p, "t2", 3.5);
  EXPECT_EQ(p.t2, 3.5);
  EXPECT_EQ(parameter_value(p, "H"), 113.0);
  EXPECT_TRUE(is_parameter_name("gamma3"));
  EXPECT_FALSE(is_parameter_name("Kx"));
  EXPECT_THROW(parameter_value(p, "Kx"), std::invalid_argument);
  EXPECT_THROW(set_parameter_value(p, "Kx", 1.0), std::invalid_argument);
  p.B.reset();
  EXPECT_THROW(parameter_value(p, "B"), std::invalid_argument);
}

// The field table is the named access: every name of parameter_names() in order, with its unit and
// its value, nothing for an absent optional field.
TEST(LiftParameters, FieldTableIsTheNamedFields) {
  LiftParameters p = test::goupitan();
  p.B.reset();
  const FieldTable<LiftParameters>& table = field_table<LiftParameters>();
  const std::vector<std::string> names = parameter_names();
  ASSERT_EQ(table.size(), names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(table[i].name, names[i]);
    EXPECT_STREQ(table[i].unit, parameter_unit(names[i]));
    EXPECT_EQ(table[i].get(p), names[i] == "B" ? FieldValue() : FieldValue(parameter_value(p, names[i])))
        << names[i];
  }
}

TEST(LiftParameters, SloshingTermOfEq5) {
  const LiftParameters p = test::goupitan();
  EXPECT_NEAR(p.sloshing_omega_squared(), 10.0 * 9.80665 * 2.5 / (71.0 * 71.0), 1e-15);
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(LiftParameters, EveryNamedFieldHasAUnit) {
  const std::vector<std::string> names = parameter_names();
  EXPECT_EQ(names.size(), 23u);  // 18 required numeric columns + H, B, d, N, E
  for (const std::string& name : names) {
    EXPECT_TRUE(is_parameter_name(name)) << name;
    EXPECT_FALSE(std::string(parameter_unit(name)).empty()) << name;
  }
  EXPECT_STREQ(parameter_unit("K"), "N/m");
  EXPECT_STREQ(parameter_unit("J3"), "kg m^2");
  EXPECT_STREQ(parameter_unit("t2"), "-");
  EXPECT_STREQ(parameter_unit("gamma3"), "N s/m");
  EXPECT_THROW((void)parameter_unit("Q"), std::invalid_argument);
}

}  // namespace
}  // namespace liftdyn

namespace liftdyn {
namespace {

TEST(LiftParameters, FieldRangesAreThoseValidateApplies) {
  const std::vector<std::string> names = parameter_names();
  for (std::size_t k = 0; k < names.size(); ++k) {
    const ParameterField field(names[k]);
    EXPECT_EQ(field.position(), static_cast<int>(k)) << names[k];
    // validate() on a design with the field at 0 says whether 0 is allowed: the field's range.
    LiftParameters p = test::goupitan();
    field.set(p, 0.0);
    const bool zero_allowed = !p.first_problem().has_value();
    EXPECT_EQ(field.range() == ParameterRange::kNonNegative, zero_allowed) << names[k];
  }
  EXPECT_EQ(ParameterField("gamma2").range(), ParameterRange::kNonNegative);
  EXPECT_EQ(ParameterField("H").range(), ParameterRange::kPositive);
  for (const ParameterRange r : {ParameterRange::kPositive, ParameterRange::kNonNegative}) {
    EXPECT_STREQ(range_violation(r, std::numeric_limits<double>::quiet_NaN()), "finite");
    EXPECT_STREQ(range_violation(r, -std::numeric_limits<double>::infinity()), "finite");
    EXPECT_EQ(range_violation(r, 1e-300), nullptr);
  }
  EXPECT_STREQ(range_violation(ParameterRange::kPositive, 0.0), "> 0");
  EXPECT_STREQ(range_violation(ParameterRange::kPositive, -0.0), "> 0");
  EXPECT_EQ(range_violation(ParameterRange::kNonNegative, -0.0), nullptr);
  EXPECT_STREQ(range_violation(ParameterRange::kNonNegative, -1e-300), ">= 0");
}

}  // namespace
}  // namespace liftdyn
