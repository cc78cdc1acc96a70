#pragma once
// The volume of a closed cell upstream of a plane x = x_s, and its gradient: the potential of
// a pressure step ΔP across the plane is Π_p = ΔP · V_up (work done on the cell by the upstream
// fluid), so −ΔP ∇V_up is the pressure load −p n dA lumped on the vertices.
//
// Divergence theorem with φ(x) = min(x, x_s) (∇·(φ e_x) = H(x_s − x)): V_up = ∮ φ n_x dA,
// evaluated per triangle at its centroid. φ is smoothed over `width` (softplus) so that Π_p
// is C¹ and an L-BFGS minimisation sees a continuous force.
#include "solver/common/types.hpp"
#include "solver/membrane/mesh.hpp"

namespace pcrit {

// Returns V_up [m³]; when grad is non-null it is resized and filled with ∂V_up/∂x_k [m²], and
// d_dxs with ∂V_up/∂x_s [m²] (the cell's smoothed cross-section at the plane).
double upstream_volume_m3(const MembraneMesh& mesh, const Vec3List& x, double x_s_m, double width_m,
                          Vec3List* grad = nullptr, double* d_dxs = nullptr);

}  // namespace pcrit
