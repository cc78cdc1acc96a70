#include "calibration/surrogate_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>

#include "calibration/csv_reader.hpp"
#include "solver/common/errors.hpp"
#include "solver/common/format.hpp"

namespace pcrit::calib {

const std::vector<std::string>& required_provenance_keys() {
  static const std::vector<std::string> keys = {"source", "resolution", "code_version", "command"};
  return keys;
}

std::map<std::string, std::string> sweep_table_provenance(bool coupled_sph, double d_over_r0, double bisection_tol,
                                                          double r0_m, const std::string& code_version,
                                                          const std::string& command) {
  char resolution[96];
  std::snprintf(resolution, sizeof resolution, "d/R0 = %.3f, bisection tol %.3f", d_over_r0, bisection_tol);
  char r0[32];
  std::snprintf(r0, sizeof r0, "%.3f", r0_m * 1e6);
  return {{"source", coupled_sph ? "coupled SPH-membrane runs (pcrit sweep --method sph)"
                                 : "quasi-static membrane push (pcrit sweep --method quasi-static)"},
          {"resolution", resolution},
          {"code_version", code_version},
          {"command", command},
          {"r0_um", r0}};
}

bool SurrogateTable::any_censored() const {
  return std::find(censored.begin(), censored.end(), 1) != censored.end();
}

namespace {
const std::vector<std::string> kHeader = {"t_over_r0", "w_over_r0", "kappa_hat", "f"};
const std::vector<std::string> kCensoredHeader = {"t_over_r0", "w_over_r0", "kappa_hat", "f", "censored"};

// Index of v in the sorted unique axis (exact match: the values were read from the same text).
std::size_t index_of(const std::vector<double>& axis, double v) {
  return static_cast<std::size_t>(std::lower_bound(axis.begin(), axis.end(), v) - axis.begin());
}

SurrogateTable table_from_csv(const CsvFile& f) {
  const bool has_censored = f.header.size() == kCensoredHeader.size();
  SurrogateTable t;
  for (const auto& c : f.comments) {
    const auto colon = c.find(':');
    if (colon == std::string::npos) continue;
    std::string key = c.substr(0, colon);
    std::string value = c.substr(colon + 1);
    value.erase(0, value.find_first_not_of(' '));
    t.provenance[key] = value;
  }
  for (const auto& key : required_provenance_keys())
    if (!t.provenance.count(key))
      csv_fail(f, f.header_line, "", "provenance comment '# " + key + ": …' missing before the header");

  struct Node {
    double t, w, k, f;
    int line;
    bool censored;
  };
  std::vector<Node> nodes;
  std::set<double> ts, ws, ks;
  for (const auto& row : f.rows) {
    Node n{csv_number(f, row, 0), csv_number(f, row, 1), csv_number(f, row, 2), csv_number(f, row, 3), row.line, false};
    if (has_censored) {
      const double c = csv_number(f, row, 4);
      if (c != 0.0 && c != 1.0)
        csv_fail(f, row.line, "censored", "must be 0 (f is the critical pressure) or 1 (f is a lower bound)");
      n.censored = c == 1.0;
    }
    if (!(n.t > 0.0)) csv_fail(f, row.line, "t_over_r0", "must be > 0");
    if (!(n.w > 0.0)) csv_fail(f, row.line, "w_over_r0", "must be > 0");
    if (!(n.k > 0.0)) csv_fail(f, row.line, "kappa_hat", "must be > 0 (interpolation is in ln κ̂)");
    if (!(n.f > 0.0)) csv_fail(f, row.line, "f", "must be > 0 (interpolation is in ln F)");
    ts.insert(n.t);
    ws.insert(n.w);
    ks.insert(n.k);
    nodes.push_back(n);
  }
  t.t_hat.assign(ts.begin(), ts.end());
  t.w_hat.assign(ws.begin(), ws.end());
  t.kappa_hat.assign(ks.begin(), ks.end());
  const int last = f.rows.back().line;
  if (t.t_hat.size() < 2) csv_fail(f, last, "t_over_r0", "needs at least 2 distinct values");
  if (t.w_hat.size() < 2) csv_fail(f, last, "w_over_r0", "needs at least 2 distinct values");
  if (t.kappa_hat.size() < 2) csv_fail(f, last, "kappa_hat", "needs at least 2 distinct values");
  const std::size_t n_total = t.t_hat.size() * t.w_hat.size() * t.kappa_hat.size();
  t.f.assign(n_total, -1.0);
  if (has_censored) t.censored.assign(n_total, 0);
  for (const auto& n : nodes) {
    const std::size_t idx = t.index(index_of(t.t_hat, n.t), index_of(t.w_hat, n.w), index_of(t.kappa_hat, n.k));
    if (t.f[idx] > 0.0) csv_fail(f, n.line, "", "duplicate grid node (t_over_r0, w_over_r0, kappa_hat)");
    t.f[idx] = n.f;
    if (has_censored) t.censored[idx] = n.censored;
  }
  for (std::size_t k = 0; k < t.kappa_hat.size(); ++k)
    for (std::size_t i = 0; i < t.t_hat.size(); ++i)
      for (std::size_t j = 0; j < t.w_hat.size(); ++j)
        if (t.at(i, j, k) < 0.0) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "grid incomplete: node (t_over_r0 %g, w_over_r0 %g, kappa_hat %g) missing",
                        t.t_hat[i], t.w_hat[j], t.kappa_hat[k]);
          csv_fail(f, last, "", buf);
        }
  return t;
}
}  // namespace

SurrogateTable load_surrogate_table(const std::string& path) {
  return table_from_csv(read_csv(path, std::vector<std::vector<std::string>>{kHeader, kCensoredHeader}));
}

SurrogateTable parse_surrogate_table(const std::string& name, const std::string& text) {
  return table_from_csv(read_csv_text(name, text, std::vector<std::vector<std::string>>{kHeader, kCensoredHeader}));
}

void write_surrogate_table(const std::string& path, const SurrogateTable& table) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write '" + path + "'");
  for (const auto& [k, v] : table.provenance) out << "# " << k << ": " << v << "\n";
  const bool with_censored = table.any_censored();
  out << "t_over_r0,w_over_r0,kappa_hat,f" << (with_censored ? ",censored" : "") << "\n";
  char buf[160];
  for (std::size_t k = 0; k < table.kappa_hat.size(); ++k)
    for (std::size_t i = 0; i < table.t_hat.size(); ++i)
      for (std::size_t j = 0; j < table.w_hat.size(); ++j) {
        std::snprintf(buf, sizeof buf, "%.10g,%.10g,%.10g,%.10g", table.t_hat[i], table.w_hat[j], table.kappa_hat[k],
                      table.at(i, j, k));
        out << buf;
        if (with_censored) out << (table.is_censored(i, j, k) ? ",1" : ",0");
        out << "\n";
      }
}

}  // namespace pcrit::calib

namespace pcrit::calib {

namespace {
// Sorted distinct values, merging those within 1e-9 relative.
std::vector<double> distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::vector<double> out;
  for (double x : v)
    if (out.empty() || std::abs(x - out.back()) > 1e-9 * std::abs(x)) out.push_back(x);
  return out;
}
std::size_t nearest(const std::vector<double>& axis, double v) {
  std::size_t best = 0;
  for (std::size_t i = 1; i < axis.size(); ++i)
    if (std::abs(axis[i] - v) < std::abs(axis[best] - v)) best = i;
  return best;
}
}  // namespace

SurrogateTable make_surrogate_table(const std::vector<CriticalPressureSample>& samples, double r0_m,
                                    std::map<std::string, std::string> provenance, double* max_spread) {
  if (samples.empty()) throw InputError("surrogate table: no samples");
  SurrogateTable t;
  t.provenance = std::move(provenance);
  std::vector<double> ts, ws, ks;
  for (const auto& s : samples) {
    if (!(s.gs_n_per_m > 0.0 && s.kappa_j > 0.0 && s.dp_c_pa > 0.0 && s.t_m > 0.0 && s.w_m > 0.0))
      throw InputError("surrogate table: samples need T, w, G_s, κ and ΔP_c > 0");
    ts.push_back(s.t_m / r0_m);
    ws.push_back(s.w_m / r0_m);
    ks.push_back(kappa_hat(s.kappa_j, s.gs_n_per_m, r0_m));
  }
  t.t_hat = distinct(ts);
  t.w_hat = distinct(ws);
  t.kappa_hat = distinct(ks);
  if (t.t_hat.size() < 2 || t.w_hat.size() < 2 || t.kappa_hat.size() < 2)
    throw InputError("surrogate table: needs at least 2 values of each of T/R0, w/R0 and kappa_hat (the grid has " +
                     std::to_string(t.t_hat.size()) + " × " + std::to_string(t.w_hat.size()) + " × " +
                     std::to_string(t.kappa_hat.size()) + ")");
  const std::size_t n = t.t_hat.size() * t.w_hat.size() * t.kappa_hat.size();
  std::vector<double> lo(n, 1e300), hi(n, -1e300), sum(n, 0.0);
  std::vector<double> sum2(n, 0.0);
  std::vector<int> count(n, 0), n_censored(n, 0);
  std::vector<std::set<double>> turns(n);
  for (std::size_t m = 0; m < samples.size(); ++m) {
    const std::size_t idx = t.index(nearest(t.t_hat, ts[m]), nearest(t.w_hat, ws[m]), nearest(t.kappa_hat, ks[m]));
    const double f = samples[m].dp_c_pa * r0_m / samples[m].gs_n_per_m;
    turns[idx].insert(samples[m].turn_deg);
    sum[idx] += f;
    sum2[idx] += f * f;
    ++count[idx];
    n_censored[idx] += samples[m].censored;
    lo[idx] = std::min(lo[idx], f);
    hi[idx] = std::max(hi[idx], f);
  }
  double spread = 0.0;
  std::vector<double> standard_error;  // of an uncensored node's mean, relative
  t.f.resize(n);
  t.censored.assign(n, 0);
  auto listed = [](const std::set<double>& v) {
    std::string out;
    for (double x : v) out += (out.empty() ? "" : ", ") + short_number(x);
    return out;
  };
  for (std::size_t k = 0; k < t.kappa_hat.size(); ++k)
    for (std::size_t i = 0; i < t.t_hat.size(); ++i)
      for (std::size_t j = 0; j < t.w_hat.size(); ++j) {
        const std::size_t idx = t.index(i, j, k);
        if (count[idx] == 0) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "surrogate table: grid incomplete, no sample at T = %.4g µm, w = %.4g µm, kappa_hat = %.4g",
                        t.t_hat[i] * r0_m * 1e6, t.w_hat[j] * r0_m * 1e6, t.kappa_hat[k]);
          throw InputError(buf);
        }
        if (n_censored[idx] != 0 && n_censored[idx] != count[idx]) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "surrogate table: at T = %.4g µm, w = %.4g µm, kappa_hat = %.4g some samples are "
                        "lower bounds (censored) and some are critical pressures; a node is one or the other",
                        t.t_hat[i] * r0_m * 1e6, t.w_hat[j] * r0_m * 1e6, t.kappa_hat[k]);
          throw InputError(buf);
        }
        if (turns[idx] != turns[0]) {
          char buf[200];
          std::snprintf(buf, sizeof buf, "surrogate table: the nodes do not hold the same mesh turns: T = %.4g µm, w = %.4g µm, "
                        "kappa_hat = %.4g has ", t.t_hat[i] * r0_m * 1e6, t.w_hat[j] * r0_m * 1e6, t.kappa_hat[k]);
          throw InputError(buf + listed(turns[idx]) + "°, the first node " + listed(turns[0]) +
                           "°; a node's mean must be over the same turns");
        }
        t.censored[idx] = n_censored[idx] > 0;
        if (t.censored[idx]) {
          t.f[idx] = hi[idx];  // by the scaling every sample bounds the same F from below: the tightest
        } else {
          t.f[idx] = sum[idx] / count[idx];
          spread = std::max(spread, (hi[idx] - lo[idx]) / t.f[idx]);
          const double c = count[idx];
          if (c > 1)
            standard_error.push_back(
                std::sqrt(std::max(0.0, sum2[idx] - c * t.f[idx] * t.f[idx]) / (c - 1) / c) / t.f[idx]);
        }
      }
  if (turns[0].size() > 1) {
    std::sort(standard_error.begin(), standard_error.end());
    char buf[240];
    std::snprintf(buf, sizeof buf, "each node the mean over %zu turns of the cell's mesh (%s°); standard error of a "
                  "node's mean %.2g %% at most, %.2g %% median", turns[0].size(), listed(turns[0]).c_str(),
                  standard_error.empty() ? 0.0 : 100 * standard_error.back(),
                  standard_error.empty() ? 0.0 : 100 * standard_error[standard_error.size() / 2]);
    t.provenance["mesh_turns"] = buf;
  }
  if (!t.any_censored()) t.censored.clear();
  if (max_spread) *max_spread = spread;
  return t;
}

}  // namespace pcrit::calib
