#include "liftdyn/crane/length_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "internal/argument_checks.hpp"

namespace liftdyn::crane {

LengthProfile LengthProfile::constant(double L) { return constant_speed(L, 0.0); }

LengthProfile LengthProfile::constant_speed(double L0, double speed) {
  detail::require_positive("L", L0);
  if (!std::isfinite(speed))
    throw std::invalid_argument(fmt::format("LengthProfile: hoist speed must be finite, got {}", speed));
  LengthProfile p;
  p.L0_ = L0;
  p.speed_ = speed;
  return p;
}

LengthProfile LengthProfile::table(std::vector<double> t, std::vector<double> L) {
  if (t.size() != L.size() || t.size() < 2)
    throw std::invalid_argument(fmt::format(
        "LengthProfile: need at least 2 points (t, L), got {} times and {} lengths", t.size(), L.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1])))
      throw std::invalid_argument(fmt::format(
          "LengthProfile: time {} must be finite and above the previous one, got {}", i + 1, t[i]));
    if (!(std::isfinite(L[i]) && L[i] > 0.0))
      throw std::invalid_argument(
          fmt::format("LengthProfile: length {} must be finite and > 0, got {}", i + 1, L[i]));
  }
  LengthProfile p;
  p.t_ = std::move(t);
  p.L_ = std::move(L);
  return p;
}

namespace {
// Index i of the table segment [t_i, t_{i+1}] holding t (clamped to the first / last segment).
std::size_t segment(const std::vector<double>& t, double time) {
  const auto it = std::upper_bound(t.begin(), t.end(), time);
  const std::size_t i = it == t.begin() ? 0 : static_cast<std::size_t>(it - t.begin()) - 1;
  return std::min(i, t.size() - 2);
}
}  // namespace

double LengthProfile::length(double t) const {
  if (t_.empty()) return L0_ + speed_ * t;
  if (t <= t_.front()) return L_.front();
  if (t >= t_.back()) return L_.back();
  const std::size_t i = segment(t_, t);
  return L_[i] + (L_[i + 1] - L_[i]) * (t - t_[i]) / (t_[i + 1] - t_[i]);
}

double LengthProfile::rate(double t) const {
  if (t_.empty()) return speed_;
  if (t < t_.front() || t >= t_.back()) return 0.0;
  const std::size_t i = segment(t_, t);
  return (L_[i + 1] - L_[i]) / (t_[i + 1] - t_[i]);
}

double LengthProfile::acceleration(double) const { return 0.0; }

double LengthProfile::min_length(double T) const {
  double m = std::min(length(0.0), length(T));
  for (std::size_t i = 0; i < t_.size(); ++i)
    if (t_[i] > 0.0 && t_[i] < T) m = std::min(m, L_[i]);
  return m;
}

bool LengthProfile::covers(double T) const { return t_.empty() || (t_.front() <= 0.0 && t_.back() >= T); }

bool LengthProfile::is_constant() const {
  if (t_.empty()) return speed_ == 0.0;
  return std::all_of(L_.begin(), L_.end(), [&](double L) { return L == L_.front(); });
}

}  // namespace liftdyn::crane
