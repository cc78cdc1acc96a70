#include "calibration/isostiffness.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "calibration/gnuplot.hpp"
#include "solver/common/errors.hpp"

namespace pcrit::calib {

bool IsostiffnessCurves::any_censored() const {
  for (const auto& row : censored)
    for (char c : row)
      if (c) return true;
  return false;
}

IsostiffnessCurves isostiffness_curves(const CriticalPressureModel& model, double t_m, double kappa_j,
                                       const std::vector<double>& gs_n_per_m, double w_lo_m, double w_hi_m, int n_w) {
  if (gs_n_per_m.empty()) throw InputError("--gs-list: give at least one G_s [N/m]");
  for (double g : gs_n_per_m)
    if (!(g > 0.0)) throw InputError("--gs-list: every G_s must be > 0 N/m");
  if (!(w_lo_m > 0.0 && w_hi_m > w_lo_m)) throw InputError("--w-range: needs 0 < lo < hi [µm]");
  if (n_w < 2) throw InputError("--n-w: must be ≥ 2");
  IsostiffnessCurves c;
  c.t_m = t_m;
  c.kappa_j = kappa_j;
  c.gs_n_per_m = gs_n_per_m;
  for (int j = 0; j < n_w; ++j) c.w_m.push_back(w_lo_m + (w_hi_m - w_lo_m) * j / (n_w - 1));
  for (double w : c.w_m) c.source.push_back(model.source_at(t_m, w));
  bool warned = false;
  for (double g : gs_n_per_m) {
    std::vector<double> row;
    std::vector<char> censored;
    for (double w : c.w_m) {
      const DesignPoint p{t_m, w, g, kappa_j};
      const Prediction pr = model.predict(p);
      if (pr.has_note() && !warned) {
        model.dp_c_pa(p);  // reports through the model's warning sink, once
        warned = true;
      }
      row.push_back(pr.dp_c_pa);
      censored.push_back(pr.censored);
    }
    c.dp_c_pa.push_back(row);
    c.censored.push_back(censored);
  }
  return c;
}

void write_isostiffness_csv(const std::string& path, const IsostiffnessCurves& c, const std::string& model_name) {
  std::ofstream out(path);
  if (!out) throw InputError("--csv: cannot write '" + path + "'");
  out << "# iso-stiffness curves from model '" << model_name << "': T = " << c.t_m * 1e6 << " um, kappa = " << c.kappa_j
      << " J\n";
  const bool with_censored = c.any_censored();
  bool with_source = false;
  for (const auto& s : c.source) with_source |= !s.empty();
  out << "w_um";
  for (double g : c.gs_n_per_m) out << ",dp_c_pa_gs_" << g * 1e6 << "_uN_per_m";
  if (with_censored)
    for (double g : c.gs_n_per_m) out << ",censored_gs_" << g * 1e6 << "_uN_per_m";
  out << (with_source ? ",table\n" : "\n");
  char buf[64];
  for (std::size_t j = 0; j < c.w_m.size(); ++j) {
    std::snprintf(buf, sizeof buf, "%.5f", c.w_m[j] * 1e6);
    out << buf;
    for (std::size_t k = 0; k < c.gs_n_per_m.size(); ++k) {
      std::snprintf(buf, sizeof buf, ",%.6g", c.dp_c_pa[k][j]);
      out << buf;
    }
    if (with_censored)
      for (std::size_t k = 0; k < c.gs_n_per_m.size(); ++k) out << (c.censored[k][j] ? ",1" : ",0");
    if (with_source) out << "," << c.source[j];
    out << "\n";
  }
}

bool plot_isostiffness(const std::string& png_path, const std::string& csv_path, const IsostiffnessCurves& c) {
  std::ostringstream s;
  s << "set datafile separator ','\nset key top right\nset grid\nset logscale y\n";
  s << "set xlabel 'narrowest width w [µm]'\nset ylabel 'critical pressure ΔP_c [Pa]'\n";
  s << "set title 'Iso-stiffness curves at T = " << c.t_m * 1e6 << " µm'\n";
  s << "plot ";
  const std::size_t n = c.gs_n_per_m.size();
  const bool with_censored = c.any_censored();
  for (std::size_t k = 0; k < n; ++k) {
    // Parenthesised: gnuplot takes a bare column() in `using` only inside an expression.
    const std::string y = "(column(" + std::to_string(k + 2) + "))";
    const std::string flag = "column(" + std::to_string(n + k + 2) + ")";
    s << (k ? ", " : "") << "'" << csv_path << "' using 1:" << (with_censored ? "(" + flag + " > 0 ? 1/0 : " + y + ")" : y)
      << " with lines lw 2 lc " << k + 1 << " title 'G_s = " << c.gs_n_per_m[k] * 1e6 << " µN/m'";
    if (with_censored)
      s << ", '' using 1:(" << flag << " > 0 ? " << y << " : 1/0) with points pt 8 lc " << k + 1
        << (k ? " notitle" : " title 'lower bound (censored: no passage without lysis)'");
  }
  s << "\n";
  return run_gnuplot(png_path, s.str());
}

}  // namespace pcrit::calib
