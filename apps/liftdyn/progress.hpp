#pragma once
/// \file progress.hpp
/// Progress lines on stderr for long runs (bisections, batch): shown only when stderr is a terminal,
/// so pipes, files and tests stay silent.

#include <string>

namespace liftdyn::cli {

/// Rewrites one status line on stderr ("\r...") while alive; clears it when destroyed.
class Progress {
 public:
  Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress();

  /// Replaces the status line with `text` (nothing happens when stderr is not a terminal).
  void update(const std::string& text);
  /// True when stderr is a terminal (isatty).
  bool enabled() const { return enabled_; }

 private:
  bool enabled_;
  std::size_t width_ = 0;  // length of the line on screen, to blank it
};

}  // namespace liftdyn::cli
