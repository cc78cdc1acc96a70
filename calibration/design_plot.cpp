#include "calibration/design_plot.hpp"

#include <cstdio>
#include <fstream>
#include <algorithm>
#include <sstream>

#include "calibration/gnuplot.hpp"
#include "solver/common/errors.hpp"

namespace pcrit::calib {

bool plot_design_map(const std::string& png_path, const DesignResult& r, const DesignOptions& o) {
  const std::string dat = png_path + ".dat";
  {
    std::ofstream out(dat);
    if (!out) throw InputError("--png: cannot write '" + dat + "'");
    out << "# t_um w_um separation feasible(1/0) dp_c_healthy_pa dp_c_stiff_pa censored(1/0)\n";
    for (int i = 0; i < o.map_n; ++i) {
      for (int j = 0; j < o.map_n; ++j) {
        const auto& e = r.map[static_cast<std::size_t>(i * o.map_n + j)];
        char buf[200];
        std::snprintf(buf, sizeof buf, "%.5f %.5f %.6g %d %.6g %.6g %d\n", e.t_m * 1e6, e.w_m * 1e6, e.separation,
                      e.feasible() ? 1 : 0, e.dp_c_healthy_pa, e.dp_c_stiff_pa, e.censored ? 1 : 0);
        out << buf;
      }
      out << "\n";
    }
  }
  // Colour range over the feasible points only (the separation often varies by a few per cent).
  double smin = 1e300, smax = -1e300;
  for (const auto& e : r.map)
    if (e.feasible()) {
      smin = std::min(smin, e.separation);
      smax = std::max(smax, e.separation);
    }
  if (!(smax > smin)) {
    smin = r.optimum.separation - 1.0;
    smax = r.optimum.separation + 1.0;
  }
  std::ostringstream s;
  s << "set cbrange [" << smin << ":" << smax << "]\nset key bottom right opaque\n";
  s << "set view map\nset pm3d map\nset palette rgbformulae 33,13,10\n";
  s << "set xlabel 'channel thickness T [µm]'\nset ylabel 'narrowest width w [µm]'\nset cblabel 'separation S'\n";
  s << "set title 'Separation of G_s = " << o.healthy_gs_n_per_m * 1e6 << " vs " << o.stiff_gs_n_per_m * 1e6
    << " µN/m (CV " << o.spread_cv << ", step " << o.dp_resolution_pa << " Pa); grey: stiff μ+2σ > " << o.max_dp_pa
    << " Pa or censored'\n";
  s << "set xrange [" << o.t_lo_m * 1e6 << ":" << o.t_hi_m * 1e6 << "]\nset yrange [" << o.w_lo_m * 1e6 << ":"
    << o.w_hi_m * 1e6 << "]\n";
  s << "splot '" << dat << "' using 1:2:($4 > 0 ? $3 : 1/0) with pm3d notitle, "
    << "'' using 1:2:($4 > 0 ? 1/0 : " << smin << ") with points pt 5 ps 0.5 lc rgb 'grey' notitle, "
    << "'-' using 1:2:3 with points pt 3 ps 3 lw 3 lc rgb 'black' title 'optimum'\n";
  s << r.optimum.t_m * 1e6 << " " << r.optimum.w_m * 1e6 << " " << r.optimum.separation << "\ne\n";
  return run_gnuplot(png_path, s.str());
}

}  // namespace pcrit::calib
