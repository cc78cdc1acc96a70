#include "calibration/surrogate_model.hpp"

#include <gsl/gsl_interp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solver/common/errors.hpp"

namespace pcrit::calib {

namespace {
// Steffen's monotone cubic on an axis of ≥ 3 nodes, linear on 2 (GSL's minimum for Steffen is 3).
const gsl_interp_type* monotone_type(std::size_t n) {
  return n >= gsl_interp_type_min_size(gsl_interp_steffen) ? gsl_interp_steffen : gsl_interp_linear;
}

// A workspace per axis length and thread, so that a query allocates nothing (gsl_interp_init
// recomputes the slopes into it).
gsl_interp* workspace(std::size_t n) {
  struct Pool {
    std::vector<gsl_interp*> by_n;
    ~Pool() {
      for (auto* p : by_n)
        if (p) gsl_interp_free(p);
    }
  };
  thread_local Pool pool;
  if (pool.by_n.size() <= n) pool.by_n.resize(n + 1, nullptr);
  if (!pool.by_n[n]) pool.by_n[n] = gsl_interp_alloc(monotone_type(n), n);
  return pool.by_n[n];
}

// ys(x) through (xs, ys) by monotone_type.
double monotone_at(const std::vector<double>& xs, const double* ys, double x) {
  gsl_interp* interp = workspace(xs.size());
  gsl_interp_init(interp, xs.data(), ys, xs.size());
  return gsl_interp_eval(interp, xs.data(), ys, x, nullptr);
}
}  // namespace

// ln F at every node and, for each (κ̂ slice, T node), its interpolant along w, built once.
// Evaluated with NULL accelerators (GSL then bisects), so a const model is safe to share between threads.
struct SurrogateModel::Slices {
  std::vector<double> ln_f;              // the table's index
  std::vector<gsl_interp*> along_w;      // [k * n_t + i]
  ~Slices() {
    for (auto* s : along_w) gsl_interp_free(s);
  }
};

SurrogateModel::SurrogateModel(SurrogateTable table, double r0_m)
    : table_(std::move(table)), r0_m_(r0_m), slices_(std::make_unique<Slices>()) {
  const std::size_t nt = table_.t_hat.size(), nw = table_.w_hat.size();
  for (double f : table_.f) slices_->ln_f.push_back(std::log(f));
  for (std::size_t k = 0; k < table_.kappa_hat.size(); ++k) {
    for (std::size_t i = 0; i < nt; ++i) {
      gsl_interp* s = gsl_interp_alloc(monotone_type(nw), nw);
      gsl_interp_init(s, table_.w_hat.data(), &slices_->ln_f[table_.index(i, 0, k)], nw);
      slices_->along_w.push_back(s);
    }
    ln_kappa_.push_back(std::log(table_.kappa_hat[k]));
  }
}

SurrogateModel::~SurrogateModel() = default;

namespace {
// Indices of the nodes bracketing v on a sorted axis (one index when v is on a node).
std::pair<std::size_t, std::size_t> bracket(const std::vector<double>& axis, double v) {
  const double rounding = 1e-9 * std::abs(axis.back());
  const auto up = std::lower_bound(axis.begin(), axis.end(), v - rounding);
  if (up == axis.end()) return {axis.size() - 1, axis.size() - 1};
  const std::size_t i = static_cast<std::size_t>(up - axis.begin());
  if (std::abs(*up - v) <= rounding || i == 0) return {i, i};
  return {i - 1, i};
}
// What counts as inside an axis: excess below 1e-9 of its span (of its top for κ̂, which is
// interpolated in its logarithm) is the rounding of the table's printed nodes (10 digits).
double axis_rounding(const std::vector<double>& axis, bool log_axis) {
  return 1e-9 * (log_axis ? axis.back() : axis.back() - axis.front());
}

bool within(const std::vector<double>& axis, double v, bool log_axis) {
  return std::abs(std::clamp(v, axis.front(), axis.back()) - v) <= axis_rounding(axis, log_axis);
}
}  // namespace

bool SurrogateModel::holds(double t_hat, double w_hat) const {
  return within(table_.t_hat, t_hat, false) && within(table_.w_hat, w_hat, false);
}

std::string SurrogateModel::censored_corner(double t_hat, double w_hat, std::size_t k_lo, std::size_t k_hi) const {
  if (table_.censored.empty()) return {};
  const auto [i0, i1] = bracket(table_.t_hat, t_hat);
  const auto [j0, j1] = bracket(table_.w_hat, w_hat);
  for (std::size_t k = k_lo; k <= k_hi; ++k)
    for (std::size_t i = i0; i <= i1; ++i)
      for (std::size_t j = j0; j <= j1; ++j)
        if (table_.is_censored(i, j, k)) {
          char buf[240];
          std::snprintf(buf, sizeof buf,
                        "the table's node T/R0 %.4g, w/R0 %.4g, kappa_hat %.4g is censored (blocked up to "
                        "F = dP R0/G_s = %.4g, then no passage without tearing the membrane)",
                        table_.t_hat[i], table_.w_hat[j], table_.kappa_hat[k], table_.at(i, j, k));
          return buf;
        }
  return {};
}

std::string SurrogateModel::censored_at(double t_m, double w_m) const {
  const double t_hat = std::clamp(t_m / r0_m_, table_.t_hat.front(), table_.t_hat.back());
  const double w_hat = std::clamp(w_m / r0_m_, table_.w_hat.front(), table_.w_hat.back());
  return censored_corner(t_hat, w_hat, 0, table_.kappa_hat.size() - 1);
}

std::optional<KappaHatRange> SurrogateModel::kappa_hat_range() const {
  return KappaHatRange{table_.kappa_hat.front(), table_.kappa_hat.back()};
}

double SurrogateModel::f(double t_hat, double w_hat, double kappa_hat) const {
  // ln F monotone-cubic along w at every (κ̂, T) node, then along T, then along ln κ̂: each pass
  // keeps monotone data monotone and puts no value outside its two neighbouring nodes' range.
  const std::size_t nt = table_.t_hat.size(), nk = ln_kappa_.size();
  std::vector<double> along_t(nt), along_k(nk);
  for (std::size_t k = 0; k < nk; ++k) {
    for (std::size_t i = 0; i < nt; ++i)
      along_t[i] = gsl_interp_eval(slices_->along_w[k * nt + i], table_.w_hat.data(),
                                   &slices_->ln_f[table_.index(i, 0, k)], w_hat, nullptr);
    along_k[k] = monotone_at(table_.t_hat, along_t.data(), t_hat);
  }
  return std::exp(monotone_at(ln_kappa_, along_k.data(), std::log(kappa_hat)));
}

Prediction SurrogateModel::predict(const DesignPoint& p) const {
  if (!(p.gs_n_per_m > 0.0) || !(p.kappa_j > 0.0) || !(p.t_m > 0.0) || !(p.w_m > 0.0))
    throw InputError("surrogate: T, w, G_s and κ must be > 0 (κ̂ = κ/(G_s R0²) is interpolated in its logarithm)");
  const double coords[3] = {p.t_m / r0_m_, p.w_m / r0_m_, kappa_hat(p.kappa_j, p.gs_n_per_m, r0_m_)};
  const std::vector<double>* axes[3] = {&table_.t_hat, &table_.w_hat, &table_.kappa_hat};
  const char* names[3] = {"T/R0", "w/R0", "kappa_hat"};
  double clamped[3];
  double dist2 = 0.0;
  std::string note;
  for (int a = 0; a < 3; ++a) {
    const double lo = axes[a]->front(), hi = axes[a]->back();
    clamped[a] = std::clamp(coords[a], lo, hi);
    if (!within(*axes[a], coords[a], a == 2)) {
      // Distance relative to the axis span (κ̂ in its logarithm, as it is interpolated).
      const double rel = a == 2 ? std::abs(std::log(coords[a] / clamped[a])) / std::log(hi / lo)
                                : std::abs(coords[a] - clamped[a]) / (hi - lo);
      dist2 += rel * rel;
      char buf[200];
      std::snprintf(buf, sizeof buf, "%s%s = %.4g is outside the table's [%.4g, %.4g] by %.3g (%.1f %% of its span)",
                    note.empty() ? "" : "; ", names[a], coords[a], lo, hi, std::abs(coords[a] - clamped[a]),
                    100.0 * rel);
      note += buf;
    }
  }
  Prediction r;
  r.dp_c_pa = p.gs_n_per_m / r0_m_ * f(clamped[0], clamped[1], clamped[2]);
  if (dist2 > 0.0) {
    r.outside_distance = std::sqrt(dist2);
    char buf[120];
    std::snprintf(buf, sizeof buf, "; distance %.3g (relative to the table's span); value taken at the nearest table point, not extrapolated",
                  r.outside_distance);
    r.note = note + buf;
  }
  const auto [k0, k1] = bracket(table_.kappa_hat, clamped[2]);
  const std::string corner = censored_corner(clamped[0], clamped[1], k0, k1);
  if (!corner.empty()) {
    r.censored = true;
    char buf[120];
    std::snprintf(buf, sizeof buf, "censored: ΔP_c ≳ %.4g Pa, a lower bound (the node enters at its bound), not a critical pressure: ", r.dp_c_pa);
    r.note += (r.note.empty() ? "" : "; ") + std::string(buf) + corner;
  }
  return r;
}

}  // namespace pcrit::calib
