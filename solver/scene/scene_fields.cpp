#include "solver/scene/scene_fields.hpp"

#include <cmath>
#include <utility>

#include "solver/common/errors.hpp"
#include "solver/common/format.hpp"
#include "solver/common/types.hpp"
#include "solver/geometry/funnel.hpp"

namespace pcrit {

namespace {
// Field rows are grouped by the module that owns the value.
std::vector<NumericField> make_numeric_fields() {
  std::vector<NumericField> f;
  auto add = [&](std::string key, std::string help, double to_si, double lo, double hi,
                 std::function<double&(Scene&)> ref, bool integer = false) {
    f.push_back({std::move(key), std::move(help), to_si, lo, hi, std::move(ref), integer});
  };
  // Geometry (paper Fig. 3).
  add("t-um", "channel thickness T [µm] (constant along the unit; ≥ the cell's 2.57 µm thickness)", kUm, 1.0, 50.0,
      [](Scene& s) -> double& { return s.geometry.t_m; });
  add("w-um", "narrowest width w at the funnel tip [µm]", kUm, 0.5, 30.0,
      [](Scene& s) -> double& { return s.geometry.w_m; });
  add("l1-um", "entrance chamber length l1 [µm]", kUm, 0.5, 100.0,
      [](Scene& s) -> double& { return s.geometry.l1_m; });
  add("l2-um", "taper length l2 [µm]", kUm, 0.5, 100.0,
      [](Scene& s) -> double& { return s.geometry.l2_m; });
  add("l3-um", "exit chamber length l3 [µm]", kUm, 0.5, 100.0,
      [](Scene& s) -> double& { return s.geometry.l3_m; });
  add("taper-angle-deg", "angle of each taper wall with the flow axis [degrees]", 1.0, 1.0, 60.0,
      [](Scene& s) -> double& { return s.geometry.taper_angle_deg; });
  add("chamber-extra-um", "shoulder rule: chamber width W = w + this [µm]", kUm, 0.5, 100.0,
      [](Scene& s) -> double& { return s.geometry.chamber_extra_m; });
  add("tip-radius-um", "radius of the funnel tip's rounded corner [µm] (0: sharp; w stays the narrowest width)", kUm, 0.0,
      2.0, [](Scene& s) -> double& { return s.geometry.tip_radius_m; });
  // Cell shape, Eq. (7), and membrane moduli, Eqs. (2)–(5).
  add("r0-um", "cell radius R0 in Eq. (7) [µm]", kUm, 1.0, 10.0,
      [](Scene& s) -> double& { return s.membrane.shape.r0_m; });
  add("c0-um", "Evans–Fung coefficient C0 [µm]", kUm, 0.0, 10.0,
      [](Scene& s) -> double& { return s.membrane.shape.c0_m; });
  add("c1-um", "Evans–Fung coefficient C1 [µm]", kUm, -20.0, 20.0,
      [](Scene& s) -> double& { return s.membrane.shape.c1_m; });
  add("c2-um", "Evans–Fung coefficient C2 [µm]", kUm, -20.0, 20.0,
      [](Scene& s) -> double& { return s.membrane.shape.c2_m; });
  add("gs-n-per-m", "membrane shear modulus G_s [N/m] (healthy ≈ 5e-6)", 1.0, 1e-8, 1e-3,
      [](Scene& s) -> double& { return s.membrane.gs_n_per_m; });
  add("kappa-j", "membrane bending modulus κ [J] (healthy ≈ 2e-19)", 1.0, 0.0, 1e-16,
      [](Scene& s) -> double& { return s.membrane.kappa_j; });
  add("kd-over-gs", "local-area coefficient k_d of Eq. (4) as a multiple of G_s [1]", 1.0, 0.0, 1e5,
      [](Scene& s) -> double& { return s.membrane.kd_over_gs; });
  add("kv-over-gs-per-r0", "volume coefficient k_v of Eq. (5) as a multiple of G_s/R0 [1]", 1.0, 0.0, 1e7,
      [](Scene& s) -> double& { return s.membrane.kv_over_gs_per_r0; });
  // Fluid (weakly compressible SPH).
  add("mu-out-pa-s", "plasma viscosity [Pa·s]", 1.0, 1e-5, 1.0,
      [](Scene& s) -> double& { return s.fluid.mu_out_pa_s; });
  add("mu-in-pa-s", "cytoplasm viscosity [Pa·s]", 1.0, 1e-5, 1.0,
      [](Scene& s) -> double& { return s.fluid.mu_in_pa_s; });
  add("rho-kg-per-m3", "fluid density [kg/m³]", 1.0, 1.0, 1e5,
      [](Scene& s) -> double& { return s.fluid.rho_kg_per_m3; });
  add("density-scale", "numerical density factor (allowed while Re ≤ 0.1, the Stokes regime) [1]", 1.0, 1.0, 1e6,
      [](Scene& s) -> double& { return s.fluid.density_scale; });
  add("mach-max", "largest Mach number allowed by the reduced sound speed [1]", 1.0, 1e-3, 0.3,
      [](Scene& s) -> double& { return s.fluid.mach_max; });
  add("h-over-d", "SPH smoothing length / particle spacing; kernel support is 2h [1]", 1.0, 1.0, 2.0,
      [](Scene& s) -> double& { return s.fluid.h_over_d; });
  // Resolution and driving.
  add("d-over-r0", "particle spacing d / R0 (paper: 0.15) [1]", 1.0, 0.03, 0.6,
      [](Scene& s) -> double& { return s.d_over_r0; });
  add("dp-pa", "pressure drop over one periodic unit ΔP = ρ g L [Pa] (> 0: the springs are sized from it)", 1.0, 0.01, 1e4,
      [](Scene& s) -> double& { return s.dp_pa; });
  add("cell-turn-deg",
      "the cell's mesh turned about its axis of symmetry before the run [degrees]: the same cell with its vertices "
      "elsewhere against the walls (the mesh's distinct orientations lie in [0, 90])",
      1.0, -360.0, 360.0, [](Scene& s) -> double& { return s.cell_turn_deg; });
  return f;
}

// A key whose values name the alternatives of an enum; `ref` reaches the enum in a scene, const or not.
template <typename E, typename Ref>
ChoiceField choice(std::string key, std::string help, std::vector<std::pair<std::string, E>> names, Ref ref) {
  std::vector<std::string> allowed;
  for (const auto& n : names) allowed.push_back(n.first);
  return {std::move(key), std::move(help), std::move(allowed),
          [names, ref](const Scene& s) {
            for (const auto& [name, value] : names)
              if (ref(s) == value) return name;
            return names.front().first;
          },
          [names, ref](Scene& s, const std::string& v) {  // v is one of `allowed` (the caller checks)
            for (const auto& [name, value] : names)
              if (name == v) ref(s) = value;
          }};
}

std::vector<ChoiceField> make_choice_fields() {
  return {
      choice<BendingReference>("bending-reference",
                               "reference angle of the bending energy (3): flat (paper, zero spontaneous curvature) "
                               "or initial (undeformed shape stress-free)",
                               {{"flat", BendingReference::Flat}, {"initial", BendingReference::Initial}},
                               [](auto& s) -> auto& { return s.membrane.bending_reference; }),
      choice<sph::WallVelocity>("wall-velocity",
                                "ghost velocity of the wall particles (no slip, docs/model.md): linear (the velocity "
                                "profile continued linearly into the wall) or quadratic (a fitted α s + β s² "
                                "continued, exact for Poiseuille flow)",
                                {{"linear", sph::WallVelocity::Linear}, {"quadratic", sph::WallVelocity::Quadratic}},
                                [](auto& s) -> auto& { return s.fluid.wall_velocity; }),
      choice<sph::ViscousStep>("viscous-step",
                               "how the coupled run steps the viscous term (docs/model.md): implicit-cell (the "
                               "cytoplasm and the membrane by backward Euler, the plasma explicit, so the cytoplasm's "
                               "viscosity does not set dt; explicit when μ_in ≤ μ_out, where it would lift nothing) "
                               "or explicit (dt ≤ 0.125 h²ρ/μ_in)",
                               {{"implicit-cell", sph::ViscousStep::ImplicitCell}, {"explicit", sph::ViscousStep::Explicit}},
                               [](auto& s) -> auto& { return s.fluid.viscous_step; }),
  };
}

}  // namespace

const std::vector<NumericField>& numeric_fields() {
  static const std::vector<NumericField> fields = make_numeric_fields();
  return fields;
}

const std::vector<ChoiceField>& choice_fields() {
  static const std::vector<ChoiceField> fields = make_choice_fields();
  return fields;
}

void validate_scene(const Scene& scene_in) {
  Scene scene = scene_in;  // the accessors hand out references; read through a copy
  for (const auto& f : numeric_fields()) {
    const double v = f.ref(scene) / f.to_si;
    if (!std::isfinite(v) || v < f.lo || v > f.hi)
      throw InputError("--" + f.key + " = " + short_number(v) + " is outside the allowed range [" + short_number(f.lo) + ", " +
                       short_number(f.hi) + "]");
    if (f.integer && v != std::round(v)) throw InputError("--" + f.key + " = " + short_number(v) + " must be an integer");
  }
  const auto& g = scene.geometry;
  const auto& shape = scene.membrane.shape;
  // The undeformed cell lies flat in the chamber: T must exceed its largest thickness.
  const double tmin_um = shape.max_thickness_m() / kUm;
  if (g.t_m / kUm < tmin_um)
    throw InputError("--t-um = " + short_number(g.t_m / kUm) + " is thinner than the undeformed cell (maximum thickness " +
                     short_number(tmin_um) + " µm from --r0-um/--c0-um/--c1-um/--c2-um): allowed range [" + short_number(tmin_um) +
                     ", 50] µm");
  // The taper narrows each side by l2·tanθ; the upstream shoulder (W − w)/2 − l2·tanθ must not be negative.
  const double narrowing_um = g.l2_m * std::tan(g.taper_angle_deg * M_PI / 180.0) / kUm;
  if (g.chamber_extra_m / kUm < 2.0 * narrowing_um)
    throw InputError("--chamber-extra-um = " + short_number(g.chamber_extra_m / kUm) +
                     " leaves a negative upstream shoulder for --l2-um = " + short_number(g.l2_m / kUm) +
                     " and --taper-angle-deg = " + short_number(g.taper_angle_deg) + ": allowed range [" +
                     short_number(2.0 * narrowing_um) + ", 100] µm");
  // The tip's arc lies within the taper and below the top of the expansion face.
  const double rho_um = g.tip_radius_m / kUm, rho_max_um = Funnel::max_tip_radius_m(g) / kUm;
  if (rho_um > rho_max_um)
    throw InputError("--tip-radius-um = " + short_number(rho_um) + " does not fit the taper (--l2-um, --taper-angle-deg) and the " +
                     "expansion face (--chamber-extra-um): allowed range [0, " + short_number(rho_max_um) + "] µm");
  // The cell (diameter 2 R0) starts in the chamber formed by l3 + l1 and the width W.
  const double diameter_um = 2.0 * shape.r0_m / kUm;
  if ((g.l1_m + g.l3_m) / kUm < diameter_um + 2.0 * scene.d_over_r0 * shape.r0_m / kUm)
    throw InputError("--l1-um + --l3-um = " + short_number((g.l1_m + g.l3_m) / kUm) +
                     " µm is too short for the cell to start in the chamber: allowed range [" +
                     short_number(diameter_um + 2.0 * scene.d_over_r0 * shape.r0_m / kUm) + ", 200] µm (cell diameter + 2d)");
  if ((g.w_m + g.chamber_extra_m) / kUm < diameter_um)
    throw InputError("--w-um + --chamber-extra-um = " + short_number((g.w_m + g.chamber_extra_m) / kUm) +
                     " µm (chamber width W) is narrower than the cell diameter " + short_number(diameter_um) +
                     " µm: allowed range [" + short_number(diameter_um) + ", 130] µm");
  if (shape.max_thickness_m() <= 0.0 || shape.thickness_m(0.0) < 0.0)
    throw InputError("--c0-um/--c1-um/--c2-um give a non-positive cell thickness: C0 must be ≥ 0 and D(r) > 0");
}

}  // namespace pcrit
