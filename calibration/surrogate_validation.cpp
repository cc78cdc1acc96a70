#include "calibration/surrogate_validation.hpp"

#include <cmath>

#include "calibration/surrogate_model.hpp"

namespace pcrit::calib {

namespace {
// Node indices kept on an axis of n nodes: both ends and every even interior index.
std::vector<std::size_t> kept(std::size_t n) {
  std::vector<std::size_t> k;
  for (std::size_t i = 0; i < n; ++i)
    if (i % 2 == 0 || i + 1 == n) k.push_back(i);
  return k;
}
}  // namespace

std::vector<HoldoutError> holdout_errors(const SurrogateTable& t, double r0_m) {
  std::vector<HoldoutError> out;
  const std::size_t n[3] = {t.t_hat.size(), t.w_hat.size(), t.kappa_hat.size()};
  const char* names[3] = {"t_over_r0", "w_over_r0", "kappa_hat"};
  const bool with_censored = t.any_censored();
  for (int axis = 0; axis < 3; ++axis) {
    if (n[axis] < 3) continue;  // nothing interior to drop
    std::vector<std::size_t> idx[3];
    for (int a = 0; a < 3; ++a)
      for (std::size_t i = 0; i < n[a]; ++i) idx[a].push_back(i);
    idx[axis] = kept(n[axis]);
    SurrogateTable sub;
    sub.provenance = t.provenance;
    for (auto i : idx[0]) sub.t_hat.push_back(t.t_hat[i]);
    for (auto j : idx[1]) sub.w_hat.push_back(t.w_hat[j]);
    for (auto k : idx[2]) sub.kappa_hat.push_back(t.kappa_hat[k]);
    for (auto k : idx[2])
      for (auto i : idx[0])
        for (auto j : idx[1]) {
          sub.f.push_back(t.at(i, j, k));
          if (with_censored) sub.censored.push_back(t.is_censored(i, j, k));
        }
    const SurrogateModel m(sub, r0_m);
    HoldoutError e;
    e.axis = names[axis];
    double sum2 = 0.0;
    for (std::size_t k = 0; k < n[2]; ++k)
      for (std::size_t i = 0; i < n[0]; ++i)
        for (std::size_t j = 0; j < n[1]; ++j) {
          const std::size_t along = axis == 0 ? i : axis == 1 ? j : k;
          if (along % 2 == 0 || along + 1 == n[axis]) continue;  // a kept node
          // G_s = 1 N/m: the dimensionless point, in the units predict() takes.
          if (with_censored && (t.is_censored(i, j, k) ||
                                m.predict({t.t_hat[i] * r0_m, t.w_hat[j] * r0_m, 1.0, t.kappa_hat[k] * r0_m * r0_m}).censored)) {
            ++e.n_censored_skipped;
            continue;
          }
          const double rel = std::abs(m.f(t.t_hat[i], t.w_hat[j], t.kappa_hat[k]) / t.at(i, j, k) - 1.0);
          sum2 += rel * rel;
          ++e.n_held_out;
          if (rel > e.max_rel) {
            e.max_rel = rel;
            e.worst_t_hat = t.t_hat[i];
            e.worst_w_hat = t.w_hat[j];
            e.worst_kappa_hat = t.kappa_hat[k];
          }
        }
    e.rms_rel = e.n_held_out ? std::sqrt(sum2 / e.n_held_out) : 0.0;
    out.push_back(e);
  }
  return out;
}

}  // namespace pcrit::calib
