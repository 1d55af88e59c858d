#pragma once
// Internal: the sections of the reproduction report. Each computes the values of the placeholders of
// its template docs/report/<name>.md.in from the engine (reproduction_report.cpp fills them in).

#include <vector>

#include "liftdyn/io/lift_data.hpp"
#include "liftdyn/report/batch.hpp"
#include "liftdyn/report/published_values.hpp"
#include "liftdyn/report/text_template.hpp"

namespace liftdyn::report::detail {

/// What every section reads: the bundled lifts, their batch rows (with the time-domain columns, exact
/// propagator) and the published values.
struct ReportContext {
  LiftTable lifts;
  std::vector<BatchRow> batch;  ///< One per lift, in file order.
  const PublishedValues* published = nullptr;

  const LiftRecord& lift(const std::string& name) const { return lifts.find(name); }
  const BatchRow& row(const std::string& name) const;
  double pub(const std::string& key) const { return published->value(key); }
  const std::string& printed(const std::string& key) const { return published->at(key).printed; }
};

/// Name of the one lift whose parameters paper 1 publishes (Sec. 3.1).
inline constexpr const char* kPublishedLift = "GouPitan2";

/// Paper 1's printed quadratic b_i(a) of Sec. 3.1, i = 12..14, e.g. "0.64 a^2 - 226".
std::string printed_quadratic(const ReportContext& context, int i);

TemplateValues paper1_table1_values(const ReportContext& context);       ///< 10_paper1_table1.md.in
TemplateValues paper1_polynomial_values(const ReportContext& context);   ///< 20_paper1_polynomial.md.in
TemplateValues paper1_time_domain_values(const ReportContext& context);  ///< 30_paper1_time_domain.md.in
TemplateValues paper1_coefficient_values(const ReportContext& context);  ///< 40_paper1_coefficients.md.in
TemplateValues paper1_design_values(const ReportContext& context);       ///< 45_paper1_design.md.in
TemplateValues paper2_values(const ReportContext& context);              ///< 50_paper2_crane.md.in

}  // namespace liftdyn::report::detail
