#pragma once
/// \file progress.hpp
/// Progress lines on stderr for long runs (sweeps, batch, bisections, sampling): shown only when stderr is a
/// terminal, so pipes, files and tests stay silent.

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

#include "liftdyn/numerics/progress.hpp"

namespace liftdyn::cli {

/// Rewrites one status line on stderr ("\r...") while alive; clears it when destroyed or clear()ed.
/// update() and count() may be called from several threads (they are serialised).
class Progress {
 public:
  Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();

  /// Replaces the status line with `text` (nothing happens when stderr is not a terminal).
  void update(const std::string& text);
  /// "label: done of total (rate/s, about N s left)", at most ten times a second and at the end.
  void count(const std::string& label, std::size_t done, std::size_t total);
  /// Blanks the status line (before the result goes to stdout).
  void clear();
  /// True when stderr is a terminal (isatty).
  bool enabled() const { return enabled_; }

 private:
  void write(const std::string& text);

  bool enabled_;
  std::size_t width_ = 0;  // length of the line on screen, to blank it
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_{};
  std::mutex mutex_;
};

/// The library's progress callback (numerics/progress.hpp) that shows `label`'s count() lines on
/// `progress`, on rank 0 and when stderr is a terminal; no callback (nothing counted) otherwise.
numerics::Progress terminal_progress(Progress& progress, const std::string& label);

/// The text of one count() line: "sweep: 120 of 20000 (85.3/s, about 233 s left)".
std::string progress_text(const std::string& label, std::size_t done, std::size_t total, double elapsed_s);

}  // namespace liftdyn::cli
