#pragma once
// A bisection's first pressure read off a surrogate table (e.g. the quasi-static one), scaled.
// A coupled SPH sweep whose every point starts near its own ΔP_c needs fewer forward runs than
// one that starts each point at the scaling guess (solver/critical/critical_pressure.hpp).
#include <functional>
#include <string>
#include <vector>

#include "calibration/surrogate_table.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit::calib {

// scale × the table's ΔP_c [Pa] at the scene's (T, w, G_s, κ). Outside the table the nearest
// table point is used and `warn` is told (it is a first guess only: the bisection brackets from it).
// With learn(), the scale becomes the ratio ΔP_c / table value of the nearest point learned so far
// (nearest in T/R0, w/R0 and log10 κ̂ = κ/(G_s R0²)): the coupled and the quasi-static ΔP_c differ by
// a factor that drifts across the grid (0.6–1.3 at d = 0.3 R0, docs/results.md), so a neighbour's
// ratio is a better guess than one fixed scale.
class TableFirstGuess {
 public:
  TableFirstGuess(SurrogateTable table, double scale, std::function<void(const std::string&)> warn = {});
  double operator()(const Scene& s) const;
  void learn(const Scene& s, double dp_c_pa);

 private:
  struct Coordinates {
    double t_hat, w_hat, log_kappa_hat;
  };
  struct Learned {
    Coordinates at;
    double ratio;  // ΔP_c / table value
  };
  static Coordinates coordinates(const Scene& s);
  double table_pa(const Scene& s) const;
  SurrogateTable table_;
  double scale_;
  std::function<void(const std::string&)> warn_;
  std::vector<Learned> learned_;
};

}  // namespace pcrit::calib
