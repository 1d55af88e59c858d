#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace liftdyn::cli {

Progress::Progress() : enabled_(isatty(fileno(stderr)) != 0) {}

Progress::~Progress() {
  if (enabled_ && width_ > 0) std::fprintf(stderr, "\r%*s\r", static_cast<int>(width_), "");
}

void Progress::update(const std::string& text) {
  if (!enabled_) return;
  const int pad = width_ > text.size() ? static_cast<int>(width_ - text.size()) : 0;
  std::fprintf(stderr, "\r%s%*s", text.c_str(), pad, "");
  std::fflush(stderr);
  width_ = text.size();
}

}  // namespace liftdyn::cli
