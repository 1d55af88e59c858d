#include "liftdyn/report/reproduction_report.hpp"

#include <functional>
#include <stdexcept>
#include <utility>

#include "liftdyn/numerics/parallel_for.hpp"
#include "sections.hpp"

namespace liftdyn::detail {
// docs/report/<name>.md.in, embedded by src/CMakeLists.txt.
extern const char* const kReportTemplate_00_header;
extern const char* const kReportTemplate_10_paper1_table1;
extern const char* const kReportTemplate_20_paper1_polynomial;
extern const char* const kReportTemplate_30_paper1_time_domain;
extern const char* const kReportTemplate_35_paper1_time_cost;
extern const char* const kReportTemplate_40_paper1_coefficients;
extern const char* const kReportTemplate_45_paper1_design;
extern const char* const kReportTemplate_50_paper2_crane;
}  // namespace liftdyn::detail

namespace liftdyn::report {

namespace detail {

const BatchRow& ReportContext::row(const std::string& name) const {
  for (const BatchRow& r : batch) {
    if (r.name == name) return r;
  }
  throw std::invalid_argument("report: no lift '" + name + "'");
}

}  // namespace detail

std::string reproduction_report() {
  using detail::ReportContext;
  ReportContext context;
  context.lifts = bundled_lift_table();
  context.published = &bundled_published_values();
  BatchOptions batch;
  batch.time_domain = true;
  for (const LiftRecord& record : context.lifts.lifts)
    context.batch.push_back(evaluate_batch_row(record, batch));

  struct Section {
    const char* name;
    const char* text;
    std::function<TemplateValues(const ReportContext&)> values;
  };
  const auto no_values = [](const ReportContext&) { return TemplateValues{}; };
  namespace t = ::liftdyn::detail;
  const std::vector<Section> sections = {
      {"00_header", t::kReportTemplate_00_header, no_values},
      {"10_paper1_table1", t::kReportTemplate_10_paper1_table1, detail::paper1_table1_values},
      {"20_paper1_polynomial", t::kReportTemplate_20_paper1_polynomial, detail::paper1_polynomial_values},
      {"30_paper1_time_domain", t::kReportTemplate_30_paper1_time_domain, detail::paper1_time_domain_values},
      {"35_paper1_time_cost", t::kReportTemplate_35_paper1_time_cost, no_values},
      {"40_paper1_coefficients", t::kReportTemplate_40_paper1_coefficients,
       detail::paper1_coefficient_values},
      {"45_paper1_design", t::kReportTemplate_45_paper1_design, detail::paper1_design_values},
      {"50_paper2_crane", t::kReportTemplate_50_paper2_crane, detail::paper2_values},
  };
  // The time-domain section dominates (42 bisections, itself parallel); the others run beside it.
  std::vector<std::string> filled(sections.size());
  numerics::parallel_for(sections.size(), 2, [&](std::size_t k) {
    const Section& s = sections[k];
    filled[k] = fill_template(s.text, s.values(context), std::string("docs/report/") + s.name + ".md.in");
  });
  std::string report;
  for (const std::string& text : filled) report += text;
  return report;
}

}  // namespace liftdyn::report
