#pragma once
// A table of the dimensionless critical pressure F = ΔP_c R0 / G_s on a full grid of
// (T/R0, w/R0, κ̂ = κ/(G_s R0²)): ΔP_c = (G_s/R0) F. File format (CSV):
//   # provenance lines `# key: value`: source, resolution, code_version, command (required);
//   other keys (e.g. r0_um) are kept as given
//   t_over_r0,w_over_r0,kappa_hat,f[,censored]
//   one row per grid node, every combination of the three axes exactly once.
// The optional column `censored` (0 or 1) marks nodes where the model has no critical pressure,
// only a lower bound: the cell stayed blocked up to ΔP = f G_s/R0 and at the next pressure the
// run tripped the membrane-stretch guard before passing ("no passage without lysis",
// docs/model.md). Such a node's f is that highest blocked pressure. Tables without censored
// nodes are written without the column.
// Validated on load: bad rows are InputErrors naming the line and column (exit 2).
#include <map>
#include <string>
#include <vector>

namespace pcrit::calib {

struct SurrogateTable {
  std::map<std::string, std::string> provenance;  // "key: value" comment lines
  std::vector<double> t_hat, w_hat, kappa_hat;    // strictly increasing axes
  std::vector<double> f;                          // f[(k * n_t + i) * n_w + j], > 0
  std::vector<char> censored;                     // same index as f; empty = no censored node

  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const { return (k * t_hat.size() + i) * w_hat.size() + j; }
  double at(std::size_t i, std::size_t j, std::size_t k) const { return f[index(i, j, k)]; }
  // f at this node is only a lower bound (see the file format above).
  bool is_censored(std::size_t i, std::size_t j, std::size_t k) const {
    return !censored.empty() && censored[index(i, j, k)];
  }
  bool any_censored() const;
};

// κ̂ = κ / (G_s R0²), the table's third axis.
inline double kappa_hat(double kappa_j, double gs_n_per_m, double r0_m) { return kappa_j / (gs_n_per_m * r0_m * r0_m); }

// Provenance keys every table must state.
const std::vector<std::string>& required_provenance_keys();

// The provenance of a table made from sweep results (`pcrit sweep --surrogate-table`, `pcrit table`):
// source (the coupled SPH model or the quasi-static push), resolution (d/R0, bisection tol), code_version,
// command and r0_um. No date: code_version identifies the build.
std::map<std::string, std::string> sweep_table_provenance(bool coupled_sph, double d_over_r0, double bisection_tol,
                                                          double r0_m, const std::string& code_version,
                                                          const std::string& command);

SurrogateTable load_surrogate_table(const std::string& path);
// The same from the file's text held in memory; `name` stands for the path in messages.
SurrogateTable parse_surrogate_table(const std::string& name, const std::string& text);
void write_surrogate_table(const std::string& path, const SurrogateTable& table);

}  // namespace pcrit::calib

namespace pcrit::calib {

// One SPH result in physical units (what `pcrit sweep` produces per case).
struct CriticalPressureSample {
  double t_m, w_m, gs_n_per_m, kappa_j, dp_c_pa;
  bool censored = false;  // dp_c_pa is the highest blocked pressure, a lower bound (see above)
  double turn_deg = 0.0;  // the cell's mesh turn it was computed with (Scene::cell_turn_deg)
};

// Turns SPH results into a table in the dimensionless form F = ΔP_c R0/G_s at
// (T/R0, w/R0, κ/(G_s R0²)). Coordinates equal to 1e-9 relative are one node; the samples must
// fill a full grid (else InputError naming the missing node). Samples at the same node (e.g. two
// G_s at one κ̂, a check of the scaling, or several mesh turns) are averaged and their spread is
// returned in *max_spread; every node must hold the same mesh turns (else InputError: the means
// would be of different meshes), and with more than one the provenance line `mesh_turns` names them
// with the standard error of a node's mean, largest and median;
// a node may not mix censored and uncensored samples (InputError).
SurrogateTable make_surrogate_table(const std::vector<CriticalPressureSample>& samples, double r0_m,
                                    std::map<std::string, std::string> provenance, double* max_spread = nullptr);

}  // namespace pcrit::calib
