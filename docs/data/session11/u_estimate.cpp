#include "solver/sph/flow_setup.hpp"
#include "solver/scene/scene.hpp"
#include <cstdio>
int main(){ for (double w : {2.4, 2.8, 3.2, 1.8}) for (double t : {2.6, 3.3, 4.0}) for (double dp : {1.0, 1.7, 3.0, 50.0}) {
  pcrit::Scene s; s.d_over_r0 = 0.3; s.geometry.w_m = w*1e-6; s.geometry.t_m = t*1e-6; s.dp_pa = dp;
  double u = 2.0*pcrit::sph::funnel_peak_velocity_estimate(s);
  double tau = s.fluid.mu_out_pa_s*s.membrane.shape.r0_m/s.membrane.gs_n_per_m;
  std::printf("w %.1f T %.1f dp %5.1f u_est %.3g m/s d/u %.3g s 2tau %.3g s\n", w, t, dp, u, s.spacing_m()/u, 2*tau);} }
