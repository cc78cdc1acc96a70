#include "calibration/surrogate_set.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include "solver/common/errors.hpp"

namespace pcrit::calib {

double table_d_over_r0(const SurrogateTable& table) {
  const auto it = table.provenance.find("resolution");
  if (it == table.provenance.end()) return std::nan("");
  const auto at = it->second.find("d/R0 =");
  if (at == std::string::npos) return std::nan("");
  try {
    return std::stod(it->second.substr(at + 6));
  } catch (const std::exception&) {
    return std::nan("");
  }
}

namespace {
// Distance in (T/R0, w/R0) from a point to a table's rectangle, to pick the nearest table when
// none holds the point.
double distance_to(const SurrogateTable& t, double t_hat, double w_hat) {
  auto off = [](const std::vector<double>& axis, double v) { return std::max({axis.front() - v, v - axis.back(), 0.0}); };
  return std::hypot(off(t.t_hat, t_hat), off(t.w_hat, w_hat));
}

std::string provenance_of(const SurrogateTable& t, const std::string& key) {
  const auto it = t.provenance.find(key);
  return it == t.provenance.end() ? std::string() : it->second;
}
}  // namespace

SurrogateSet::SurrogateSet(std::vector<Member> members, double r0_m) : r0_m_(r0_m) {
  if (members.empty()) throw InputError("--table: at least one table is needed");
  std::vector<double> d(members.size());
  for (std::size_t i = 0; i < members.size(); ++i) d[i] = table_d_over_r0(members[i].table);
  std::vector<std::size_t> order(members.size());
  std::iota(order.begin(), order.end(), 0);
  // Finest first; NaN (no resolution stated) after every number.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (std::isnan(d[a])) return false;
    return std::isnan(d[b]) || d[a] < d[b];
  });
  const std::string source = provenance_of(members[order[0]].table, "source");
  for (std::size_t i : order) {
    const std::string s = provenance_of(members[i].table, "source");
    if (s != source)
      throw InputError("--table: " + members[i].label + " comes from '" + s + "' and " + members[order[0]].label +
                       " from '" + source + "'; the tables of one model must come from one source");
    labels_.push_back(members[i].label);
    d_over_r0_.push_back(d[i]);
    models_.push_back(std::make_unique<SurrogateModel>(std::move(members[i].table), r0_m));
  }
  const auto k = kappa_hat_range();
  if (!(k->lo <= k->hi))
    throw InputError("--table: the tables share no kappa_hat range (each must span the κ̂ the fit may try)");
}

std::size_t SurrogateSet::member_at(double t_m, double w_m) const {
  const double t_hat = t_m / r0_m_, w_hat = w_m / r0_m_;
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < models_.size(); ++i) {
    if (models_[i]->holds(t_hat, w_hat)) return i;  // the finest table that holds the point
    const double dist = distance_to(models_[i]->table(), t_hat, w_hat);
    if (dist < best_d) best_d = dist, best = i;
  }
  return best;
}

Prediction SurrogateSet::predict(const DesignPoint& p) const {
  const std::size_t i = member_at(p.t_m, p.w_m);
  Prediction r = models_[i]->predict(p);
  if (!r.note.empty()) r.note = "table " + labels_[i] + ": " + r.note;
  return r;
}

std::optional<KappaHatRange> SurrogateSet::kappa_hat_range() const {
  KappaHatRange k{0.0, std::numeric_limits<double>::infinity()};
  for (const auto& m : models_) {
    const auto r = m->kappa_hat_range();
    k.lo = std::max(k.lo, r->lo);
    k.hi = std::min(k.hi, r->hi);
  }
  return k;
}

std::string SurrogateSet::censored_at(double t_m, double w_m) const {
  const std::size_t i = member_at(t_m, w_m);
  const std::string why = models_[i]->censored_at(t_m, w_m);
  return why.empty() ? why : "table " + labels_[i] + ": " + why;
}

std::string SurrogateSet::source_at(double t_m, double w_m) const {
  const std::size_t i = member_at(t_m, w_m);
  char d[48];
  if (std::isnan(d_over_r0_[i]))
    std::snprintf(d, sizeof d, " (no d/R0 stated)");
  else
    std::snprintf(d, sizeof d, " (d/R0 %.3g)", d_over_r0_[i]);
  return labels_[i] + d;
}

}  // namespace pcrit::calib
