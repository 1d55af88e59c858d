#include "progress.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "distributed.hpp"

namespace liftdyn::cli {

Progress::Progress() : enabled_(isatty(fileno(stderr)) != 0) {}

Progress::~Progress() { clear(); }

void Progress::write(const std::string& text) {
  const int pad = width_ > text.size() ? static_cast<int>(width_ - text.size()) : 0;
  std::fprintf(stderr, "\r%s%*s", text.c_str(), pad, "");
  if (text.empty()) std::fputc('\r', stderr);
  std::fflush(stderr);
  width_ = text.size();
}

void Progress::update(const std::string& text) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  write(text);
}

void Progress::count(const std::string& label, std::size_t done, std::size_t total) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  const auto now = std::chrono::steady_clock::now();
  if (done < total && now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  write(progress_text(label, done, total, std::chrono::duration<double>(now - start_).count()));
}

void Progress::clear() {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  if (width_ > 0) write("");
}

numerics::Progress terminal_progress(Progress& progress, const std::string& label) {
  numerics::Progress callback;
  if (progress.enabled() && is_root_process()) {
    callback.report = [&progress, label](std::uint64_t done, std::uint64_t total) {
      progress.count(label, done, total);
    };
  }
  return callback;
}

std::string progress_text(const std::string& label, std::size_t done, std::size_t total, double elapsed_s) {
  std::string text = fmt::format("{}: {} of {}", label, done, total);
  if (done == 0 || !(elapsed_s > 0.0)) return text;
  const double rate = static_cast<double>(done) / elapsed_s;
  const double left = static_cast<double>(total - done) / rate;
  return text + fmt::format(" ({:.3g}/s, about {:.0f} s left)", rate, left);
}

}  // namespace liftdyn::cli
