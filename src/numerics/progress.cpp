#include "liftdyn/numerics/progress.hpp"

namespace liftdyn::numerics {

ProgressReporter::ProgressReporter(const Progress& progress, std::uint64_t total)
    : progress_(progress), total_(total), active_(static_cast<bool>(progress.report)) {
  if (active_) report(0);
}

void ProgressReporter::report(std::uint64_t done) {
  last_ = std::chrono::steady_clock::now();
  reported_ = done;
  progress_.report(done, total_);
}

void ProgressReporter::poll() {
  if (!active_ || stopped_.load()) return;
  if (std::chrono::steady_clock::now() - last_ < progress_.interval) return;
  try {
    report(done_.load(std::memory_order_relaxed));
  } catch (...) {
    error_ = std::current_exception();
    stopped_.store(true);
  }
}

void ProgressReporter::rethrow() const {
  if (stopped_.load()) std::rethrow_exception(error_);
}

void ProgressReporter::finish() {
  if (active_ && reported_ != total_) report(total_);
}

}  // namespace liftdyn::numerics
