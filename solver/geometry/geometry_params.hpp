#pragma once
// Funnel geometry of one periodic unit (paper Fig. 3; docs/model.md, "Funnel geometry"). SI units.
namespace pcrit {

struct GeometryParams {
  double t_m = 3.0e-6;              // channel thickness T (constant along the unit)
  double w_m = 2.4e-6;              // narrowest width w (funnel tip)
  double l1_m = 7.6e-6;             // entrance chamber length
  double l2_m = 12.0e-6;            // taper length
  double l3_m = 4.4e-6;             // exit chamber length
  double taper_angle_deg = 14.0;    // angle of each taper wall with the x axis
  double chamber_extra_m = 9.6e-6;  // shoulder rule: chamber width W = w + chamber_extra
  double tip_radius_m = 1.0e-6;     // radius of the tip's rounded corner (0: sharp); w stays the narrowest width
};

}  // namespace pcrit
