#pragma once
// Membrane constants of the particle–spring model (paper Eqs. (2)–(5); docs/model.md, "The cell"). SI units.
#include "solver/membrane/evans_fung.hpp"

namespace pcrit {

// Reference angle of the bending energy (3): `Flat` is the paper's zero spontaneous
// curvature; `Initial` makes the undeformed biconcave shape stress-free.
enum class BendingReference { Flat, Initial };

struct MembraneParams {
  EvansFungShape shape;
  double gs_n_per_m = 5.0e-6;    // shear modulus G_s = (√3/4) k_s
  double kappa_j = 2.0e-19;      // bending modulus κ = k_b / (2√3)
  double kd_over_gs = 100.0;     // local-area coefficient k_d as a multiple of G_s
  double kv_over_gs_per_r0 = 1000.0;  // volume coefficient k_v as a multiple of G_s / R0
  BendingReference bending_reference = BendingReference::Flat;

  double ks_n_per_m() const;  // spring constant k_s = 4 G_s / √3
  double kb_j() const;        // bending constant k_b = 2√3 κ
  double kd_n_per_m() const { return kd_over_gs * gs_n_per_m; }
  double kv_pa() const { return kv_over_gs_per_r0 * gs_n_per_m / shape.r0_m; }
};

}  // namespace pcrit
