#include "liftdyn/shiplift/design_batch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <memory>
#include <thread>

#include "liftdyn/shiplift/stability.hpp"
#include "support/progress_recorder.hpp"
#include "support/test_utils.hpp"

namespace liftdyn {
namespace {

/// n designs around GouPitan2 and ShuiKou (K, C, t2, Cs scaled by 0.5..2 in a fixed pattern), held
/// as contiguous columns, except t1: one value for all (stride 0), and gamma2: every other double of an
/// interleaved array (stride 16 bytes).
class Designs {
 public:
  explicit Designs(std::size_t n) : n_(n) {
    const LiftTable table = test::bundled_lifts();
    const LiftParameters base[] = {table.find("GouPitan2").parameters, table.find("ShuiKou").parameters};
    for (std::size_t i = 0; i < n; ++i) {
      LiftParameters p = base[i % 2];
      p.t1 = base[0].t1;
      const double scale = 0.5 + 1.5 * static_cast<double>((i * 7) % 11) / 10.0;
      p.K *= scale;
      p.C /= scale;
      p.t2 *= 0.5 + 1.5 * static_cast<double>((i * 3) % 7) / 6.0;
      p.Cs *= 0.5 + 1.5 * static_cast<double>((i * 5) % 13) / 12.0;
      p.name.clear();
      p.H = 50.0 + static_cast<double>(i);
      scalar_.push_back(p);
      for (const std::string& f : parameter_names()) {
        if (f != "t1" && f != "gamma2" && is_column(f)) values_[f].push_back(parameter_value(p, f));
      }
      interleaved_.push_back(p.gamma2);
      interleaved_.push_back(-1.0);  // not read
    }
    t1_ = base[0].t1;
  }

  /// The columns, pointing into this object.
  DesignColumns columns() const {
    DesignColumns d;
    for (const auto& [field, v] : values_) d.add(field, {v.data(), sizeof(double), n_});
    d.add("t1", {&t1_, 0, n_});
    d.add("gamma2", {interleaved_.data(), 2 * sizeof(double), n_});
    return d;
  }
  const LiftParameters& scalar(std::size_t i) const { return scalar_[i]; }
  std::vector<double>& column(const std::string& field) { return values_.at(field); }
  std::size_t size() const { return n_; }

 private:
  static bool is_column(const std::string& f) { return f == "H" || model_input_index(f.c_str()) >= 0; }
  std::size_t n_;
  std::vector<LiftParameters> scalar_;
  std::map<std::string, std::vector<double>> values_;
  std::vector<double> interleaved_;
  double t1_ = 0.0;
};

struct CriticalOut {
  explicit CriticalOut(std::size_t n) : a_cr(n, -1.0), status(n, -1), evaluations(n, -1) {}
  CriticalDistanceColumns columns() { return {a_cr.data(), status.data(), evaluations.data()}; }
  std::vector<double> a_cr;
  std::vector<std::int8_t> status;
  std::vector<std::int32_t> evaluations;
};

void expect_row(const CriticalOut& out, std::size_t i, const CriticalDistance& c) {
  SCOPED_TRACE("design " + std::to_string(i));
  EXPECT_EQ(out.status[i], static_cast<std::int8_t>(c.status));
  EXPECT_EQ(out.evaluations[i], c.evaluations);
  if (c.value())
    EXPECT_EQ(out.a_cr[i], c.a_cr);  // bit for bit
  else
    EXPECT_TRUE(std::isnan(out.a_cr[i]));
}

TEST(DesignBatch, CriticalDistancesAreTheScalarCallsBitForBit) {
  const Designs designs(24);
  const DesignColumns columns = designs.columns();
  ASSERT_EQ(columns.size(), 24u);
  for (const int threads : {1, 3}) {
    for (const bool undamped : {false, true}) {
      DesignBatchOptions batch;
      batch.threads = threads;
      batch.undamped = undamped;
      CriticalDistanceOptions options;
      options.variant = undamped ? ModelVariant::kAppendixA : ModelVariant::kEq12;
      CriticalOut statics(designs.size()), eigens(designs.size());
      a_cr_static_batch(columns, options, batch, statics.columns());
      a_cr_eigen_batch(columns, options, batch, eigens.columns());
      for (std::size_t i = 0; i < designs.size(); ++i) {
        const LiftParameters p = undamped ? designs.scalar(i).undamped() : designs.scalar(i);
        EXPECT_EQ(columns.design(i).H, designs.scalar(i).H);
        expect_row(statics, i, a_cr_static(p, options));
        expect_row(eigens, i, a_cr_eigen(p, options));
      }
    }
  }
}

TEST(DesignBatch, StatusesOtherThanFoundAreTheScalarOnes) {
  const Designs designs(6);
  CriticalDistanceOptions options;
  options.search.a_max = 5.0;  // below every a_cr: unstable at the maximum
  CriticalOut out(designs.size());
  a_cr_static_batch(designs.columns(), options, {}, out.columns());
  for (std::size_t i = 0; i < designs.size(); ++i) {
    EXPECT_EQ(out.status[i], static_cast<std::int8_t>(CriticalStatus::kUnstableAtMaximum));
    expect_row(out, i, a_cr_static(designs.scalar(i), options));
  }
}

TEST(DesignBatch, SpectralAbscissaAndStableAreTheScalarCalls) {
  const Designs designs(30);
  std::vector<double> a(designs.size());
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = 5.0 + 35.0 * static_cast<double>(i) / 29.0;
  std::vector<double> sigma(designs.size());
  std::vector<TriState> stable(designs.size());
  DesignBatchOptions batch;
  batch.threads = 2;
  spectral_abscissa_batch(designs.columns(), {a.data(), sizeof(double), a.size()}, ModelVariant::kEq12, batch,
                          sigma.data());
  stable_batch(designs.columns(), {a.data(), sizeof(double), a.size()}, ModelVariant::kEq12, batch,
               stable.data());
  int stable_count = 0;
  for (std::size_t i = 0; i < designs.size(); ++i) {
    const StateMatrix A = state_matrix(designs.scalar(i), a[i]);
    EXPECT_EQ(sigma[i], spectral_abscissa(A)) << i;
    EXPECT_EQ(stable[i], is_stable(spectral_verdict(A))) << i;
    stable_count += stable[i] == TriState::kTrue;
  }
  EXPECT_GT(stable_count, 0);
  EXPECT_LT(stable_count, static_cast<int>(designs.size()));
  const double one_a = 30.0;
  spectral_abscissa_batch(designs.columns(), {&one_a, 0, designs.size()}, ModelVariant::kAppendixA, {},
                          sigma.data());
  EXPECT_EQ(sigma[7], spectral_abscissa(state_matrix(designs.scalar(7), 30.0, ModelVariant::kAppendixA)));
}

/// The message of the std::invalid_argument `f` throws.
template <class F>
std::string invalid_argument_of(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no std::invalid_argument";
}

TEST(DesignBatch, TheLowestDesignOutOfRangeIsReportedInTheScalarCallsWords) {
  Designs designs(600);  // three blocks
  designs.column("K")[450] = -1.0;
  designs.column("K")[300] = -2.0;
  designs.column("gamma1")[300] = std::numeric_limits<double>::quiet_NaN();
  designs.column("a0")[300] = 0.0;
  designs.column("a0")[520] = -5.0;
  designs.column("t2")[10] = 0.0;  // allowed, as in the scalar call
  designs.column("H")[12] = 1.0;
  CriticalOut out(designs.size());
  for (const int threads : {1, 2, 3}) {
    DesignBatchOptions batch;
    batch.threads = threads;
    const DesignColumns columns = designs.columns();
    // In design 300 the first bad field in the lifts file's order, as LiftParameters::validate() says.
    EXPECT_EQ(invalid_argument_of([&] { a_cr_static_batch(columns, {}, batch, out.columns()); }),
              "design 300: lift <unnamed>: a0 must be > 0, got 0");
    EXPECT_EQ(invalid_argument_of([&] { a_cr_eigen_batch(columns, {}, batch, out.columns()); }),
              "design 300: lift <unnamed>: a0 must be > 0, got 0");
  }
  designs.column("a0")[300] = designs.column("a0")[301];
  designs.column("K")[300] = designs.column("K")[301];
  EXPECT_EQ(invalid_argument_of([&] { a_cr_static_batch(designs.columns(), {}, {}, out.columns()); }),
            "design 300: lift <unnamed>: gamma1 must be finite, got nan");
  designs.column("gamma1")[300] = 0.0;
  designs.column("H")[5] = 0.0;
  EXPECT_EQ(invalid_argument_of([&] { a_cr_static_batch(designs.columns(), {}, {}, out.columns()); }),
            "design 5: lift <unnamed>: H must be > 0, got 0");
  designs.column("H")[5] = 1.0;
  EXPECT_EQ(invalid_argument_of([&] { a_cr_static_batch(designs.columns(), {}, {}, out.columns()); }),
            "design 450: lift <unnamed>: K must be > 0, got -1");
  designs.column("K")[450] = designs.column("K")[451];
  designs.column("a0")[520] = designs.column("a0")[521];
  a_cr_static_batch(designs.columns(), {}, {}, out.columns());
  EXPECT_EQ(out.status[10], static_cast<std::int8_t>(CriticalStatus::kFailed));  // t2 = 0: det S = 0
  EXPECT_EQ(out.status[12], static_cast<std::int8_t>(CriticalStatus::kFound));
}

TEST(DesignBatch, AnEvaluationErrorNamesItsDesign) {
  const Designs designs(300);
  std::vector<double> a(designs.size(), 20.0);
  a[290] = -1.0;
  a[270] = std::numeric_limits<double>::infinity();
  std::vector<double> sigma(designs.size());
  for (const int threads : {1, 2})
    EXPECT_EQ(invalid_argument_of([&] {
                DesignBatchOptions batch;
                batch.threads = threads;
                spectral_abscissa_batch(designs.columns(), {a.data(), sizeof(double), a.size()},
                                        ModelVariant::kEq12, batch, sigma.data());
              }),
              "design 270: a must be finite and > 0, got inf");
  EXPECT_EQ(invalid_argument_of([&] {
              spectral_abscissa_batch(designs.columns(), {a.data(), sizeof(double), 3}, ModelVariant::kEq12,
                                      {}, sigma.data());
            }),
            "spectral_abscissa: a must have one value per design (300), got 3");
}

TEST(DesignBatch, ColumnsAreCheckedByName) {
  const std::vector<double> v(3, 1.0), w(2, 1.0);
  DesignColumns d;
  EXPECT_EQ(invalid_argument_of([&] {
              d.add("Kx", {v.data(), sizeof(double), 3});
            }),
            "designs: unknown field 'Kx'");
  d.add("K", {v.data(), sizeof(double), 3});
  EXPECT_EQ(invalid_argument_of([&] {
              d.add("K", {v.data(), sizeof(double), 3});
            }),
            "designs: field 'K' given twice");
  EXPECT_EQ(invalid_argument_of([&] {
              d.add("C", {w.data(), sizeof(double), 2});
            }),
            "designs: columns of different lengths (3 and 2)");
  EXPECT_EQ(invalid_argument_of([&] { d.require_complete(); }), "designs: missing field 'a0'");
  for (const std::string& f : parameter_names())
    if (f != "K" && f != "Cs") d.add(f, {v.data(), sizeof(double), 3});
  EXPECT_EQ(invalid_argument_of([&] { d.require_complete(); }), "designs: missing field 'Cs'");
  CriticalOut out(3);
  EXPECT_EQ(invalid_argument_of([&] { a_cr_static_batch(d, {}, {}, out.columns()); }),
            "designs: missing field 'Cs'");
  DesignBatchOptions batch;
  batch.threads = -1;
  d.add("Cs", {v.data(), sizeof(double), 3});
  EXPECT_NE(invalid_argument_of([&] {
              a_cr_static_batch(d, {}, batch, out.columns());
            }).find("a_cr_static: threads must be >= 0"),
            std::string::npos);
  CriticalDistanceOptions bad;
  bad.search.step_ratio = 1.0;
  EXPECT_NE(invalid_argument_of([&] { a_cr_static_batch(d, bad, {}, out.columns()); }).find("step_ratio"),
            std::string::npos);
  DesignColumns none;
  for (const std::string& f : parameter_names()) none.add(f, {v.data(), sizeof(double), 0});
  a_cr_static_batch(none, {}, {}, out.columns());  // no designs: nothing to do
  EXPECT_EQ(out.status[0], -1);
}

struct Stop {};

TEST(DesignBatch, AProgressCallbackThatThrowsStopsEveryWorker) {
  const std::size_t blocks = 100;
  const Designs designs(blocks * kDesignBlock);
  const double a = 30.0;
  for (const int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    std::vector<double> sigma(designs.size(), std::numeric_limits<double>::quiet_NaN());
    DesignBatchOptions batch;
    batch.threads = threads;
    batch.progress.interval = std::chrono::nanoseconds(0);
    int calls = 0;
    const std::thread::id caller = std::this_thread::get_id();
    batch.progress.report = [&](std::uint64_t, std::uint64_t total) {
      EXPECT_EQ(std::this_thread::get_id(), caller);
      EXPECT_EQ(total, designs.size());
      if (++calls == 3) throw Stop{};  // the start, after one block, after two
    };
    EXPECT_THROW(spectral_abscissa_batch(designs.columns(), {&a, 0, designs.size()}, ModelVariant::kEq12,
                                         batch, sigma.data()),
                 Stop);
    EXPECT_EQ(calls, 3);
    // Two blocks on the calling thread, at most a few on the others: far from the 100 blocks.
    std::size_t written = 0;
    for (const double s : sigma) written += !std::isnan(s);
    EXPECT_GE(written, 2 * kDesignBlock);
    EXPECT_LT(written, blocks * kDesignBlock / 2);
  }
}

TEST(DesignBatch, ProgressCountsTheDesignsToTheTotalAndChangesNothing) {
  const Designs designs(3 * kDesignBlock + 5);
  CriticalOut plain(designs.size()), reported(designs.size());
  DesignBatchOptions batch;
  batch.threads = 2;
  a_cr_eigen_batch(designs.columns(), {}, batch, plain.columns());
  test::ProgressRecorder recorder(designs.size());
  batch.progress = recorder.progress();
  a_cr_eigen_batch(designs.columns(), {}, batch, reported.columns());
  recorder.expect_complete_run();
  // Bit for bit (NaN where not found).
  EXPECT_EQ(std::memcmp(plain.a_cr.data(), reported.a_cr.data(), designs.size() * sizeof(double)), 0);
  EXPECT_EQ(plain.status, reported.status);
  EXPECT_EQ(plain.evaluations, reported.evaluations);
}

}  // namespace
}  // namespace liftdyn
