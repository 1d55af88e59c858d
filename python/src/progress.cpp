/// Progress and Ctrl-C for the long calls that run without the GIL (bindings.hpp python_progress()).

#include <chrono>
#include <memory>

#include "bindings.hpp"

namespace liftdyn::python {
namespace {

/// Time between two checks for signals: a fraction of the 0.5 s in which Ctrl-C must be honoured.
constexpr std::chrono::milliseconds kSignalCheckInterval{20};
/// Least time between two calls of a Python progress callable (the first and the last excepted).
constexpr std::chrono::milliseconds kCallbackInterval{100};

/// Shared by the copies of one call's callback.
struct CallbackState {
  py::handle callback;  ///< Not owned: the caller's object, alive for the call.
  std::chrono::steady_clock::time_point last{};
};

}  // namespace

numerics::Progress python_progress(const py::object& callback) {
  auto state = std::make_shared<CallbackState>();
  if (!callback.is_none()) state->callback = callback;
  numerics::Progress progress;
  progress.interval = kSignalCheckInterval;
  progress.report = [state](std::uint64_t done, std::uint64_t total) {
    const py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    if (!state->callback) return;
    const auto now = std::chrono::steady_clock::now();
    if (done != 0 && done != total && now - state->last < kCallbackInterval) return;
    state->last = now;
    state->callback(done, total);
  };
  return progress;
}

}  // namespace liftdyn::python
