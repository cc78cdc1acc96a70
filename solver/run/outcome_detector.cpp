#include "solver/run/outcome_detector.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace pcrit {

const char* to_string(BlockRule r) {
  switch (r) {
    case BlockRule::NoiseFloor: return "noise-floor";
    case BlockRule::Observation: return "observation";
    default: return "displacement";
  }
}

namespace {
// R.m.s. residual of the least-squares quadratic x(t) through the samples (n − 3 degrees of freedom).
double quadratic_residual_m(const std::vector<std::pair<double, double>>& s) {
  const Eigen::Index n = static_cast<Eigen::Index>(s.size());
  const double t_mid = 0.5 * (s.front().first + s.back().first);
  const double half = std::max(0.5 * (s.back().first - s.front().first), 1e-300);
  const double x_mid = s[s.size() / 2].second;
  Eigen::MatrixXd a(n, 3);
  Eigen::VectorXd b(n);
  for (Eigen::Index k = 0; k < n; ++k) {
    const double u = (s[k].first - t_mid) / half;  // scaled to [−1, 1]: a well-conditioned fit
    a(k, 0) = 1.0, a(k, 1) = u, a(k, 2) = u * u;
    b(k) = s[k].second - x_mid;
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  return (a * c - b).norm() / std::sqrt(static_cast<double>(std::max<Eigen::Index>(1, n - 3)));
}

double median(std::vector<double> v) {
  const std::size_t h = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + h, v.end());
  if (v.size() % 2) return v[h];
  return 0.5 * (v[h] + *std::max_element(v.begin(), v.begin() + h));
}
}  // namespace

void OutcomeDetector::measure_noise(double t) {
  block_.emplace_back(t, history_.back().second);
  if (static_cast<int>(block_.size()) >= std::max(4, c_.noise_block_samples)) {
    block_noise_.emplace_back(t, quadratic_residual_m(block_));
    block_.clear();
  }
  while (!block_noise_.empty() && block_noise_.front().first <= t - c_.window_s) block_noise_.pop_front();
  if (block_noise_.empty()) return;
  std::vector<double> r;
  r.reserve(block_noise_.size());
  for (const auto& b : block_noise_) r.push_back(b.second);
  noise_ = median(std::move(r));
}

bool OutcomeDetector::drift_within_noise() {
  // The slope over the samples of the last window (the oldest kept one is a window old), about the
  // oldest sample: a cell exactly at rest has a drift of exactly 0.
  const auto [t0, x0] = history_.front();
  double tm = 0, xm = 0;
  for (const auto& [t, x] : history_) tm += t - t0, xm += x - x0;
  tm /= static_cast<double>(history_.size()), xm /= static_cast<double>(history_.size());
  double stt = 0, stx = 0;
  for (const auto& [t, x] : history_) stt += (t - t0 - tm) * (t - t0 - tm), stx += (t - t0 - tm) * (x - x0 - xm);
  if (stt <= 0) return false;
  drift_ = std::abs(stx / stt);
  if (noise_ < 0) return false;
  drift_floor_ = c_.noise_z * noise_ / std::sqrt(stt);
  return drift_ <= drift_floor_;  // a floor of exactly 0 (no jitter) still stops a cell exactly at rest
}

Outcome OutcomeDetector::record(double t, double x_centre, double x_min, double x_max) {
  if (outcome_ != Outcome::Undecided) return outcome_;
  if (x_min > c_.x_tip_m) return outcome_ = Outcome::Passed;
  const bool in_funnel = x_max > c_.x_taper_start_m;
  if (in_funnel && t_entry_ < 0) t_entry_ = t;
  if (c_.rule == BlockRule::Observation) {
    if (t_entry_ >= 0 && t - t_entry_ >= c_.window_s) outcome_ = Outcome::Blocked;
    return outcome_;
  }
  history_.emplace_back(t, x_centre);
  // Keep the oldest sample that is at least one window old, and everything after it.
  while (history_.size() > 2 && history_[1].first <= t - c_.window_s) history_.pop_front();
  if (c_.rule == BlockRule::NoiseFloor) measure_noise(t);
  if (history_.front().first <= t - c_.window_s) {
    window_disp_ = std::abs(x_centre - history_.front().second);
    const bool stopped =
        c_.rule == BlockRule::NoiseFloor ? drift_within_noise() : window_disp_ < c_.stop_displacement_m;
    if (in_funnel && t >= c_.earliest_block_s && stopped) outcome_ = Outcome::Blocked;
  }
  return outcome_;
}

}  // namespace pcrit
