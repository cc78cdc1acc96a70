#pragma once
// Iso-stiffness curves (paper Fig. 5 style): ΔP_c against w at fixed T for several G_s, so a
// lab can read a cell's stiffness off one measurement.
#include <string>
#include <vector>

#include "calibration/critical_pressure_model.hpp"

namespace pcrit::calib {

struct IsostiffnessCurves {
  double t_m = 0.0, kappa_j = 0.0;
  std::vector<double> w_m;
  std::vector<double> gs_n_per_m;
  std::vector<std::vector<double>> dp_c_pa;  // [gs][w]
  std::vector<std::vector<char>> censored;   // [gs][w]: dp_c_pa there is only a lower bound
  std::vector<std::string> source;           // [w]: the part of the model that answered (source_at); "" for one part
  bool any_censored() const;
};

IsostiffnessCurves isostiffness_curves(const CriticalPressureModel& model, double t_m, double kappa_j,
                                       const std::vector<double>& gs_n_per_m, double w_lo_m, double w_hi_m, int n_w);

// CSV: w_um, then one column dp_c_pa_gs_<G in µN/m>; where any value is censored, then one column
// censored_gs_<G in µN/m> (1: that ΔP_c is a lower bound); for a model of several tables, last a
// column `table` naming the one that answered (the curves step where it changes). The PNG draws censored values as
// open triangles, not on the curve.
void write_isostiffness_csv(const std::string& path, const IsostiffnessCurves& c, const std::string& model_name);
bool plot_isostiffness(const std::string& png_path, const std::string& csv_path, const IsostiffnessCurves& c);

}  // namespace pcrit::calib
