#include "solver/sph/implicit_viscosity.hpp"

#include <omp.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "solver/common/errors.hpp"

namespace pcrit::sph {

void ImplicitViscosity::assemble(const Particles& p, const NeighbourList& nl, const std::vector<double>& pair_coef) {
  const std::size_t n = p.size();
  row_of_.assign(n, -1);
  row_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (p.phase[i] != Phase::Wall && in_mask(p.phase[i], phases_)) {
      row_of_[i] = static_cast<std::int32_t>(row_.size());
      row_.push_back(static_cast<std::uint32_t>(i));
    }
  const std::size_t nr = row_.size();
  const auto& off = nl.offsets();
  const auto& nb = nl.neighbours();
  // Two passes over the rows' lists, both parallel and branch-free (the two kinds of neighbour
  // come in no order): count each row's implicit and fixed neighbours, then copy the coefficients,
  // each entry written to both arrays and kept in one. Every row has one slot of slack after its
  // kept entries, where the entries not kept land. Pairs beyond 2h have a_ij = 0 and are left out.
  off_.assign(nr + 1, 0), end_.assign(nr, 0), fixed_off_.assign(nr + 1, 0), fixed_end_.assign(nr, 0);
  sum_.assign(nr, 0.0);
#pragma omp parallel for schedule(static)
  for (std::size_t r = 0; r < nr; ++r) {
    const std::size_t i = row_[r];
    std::uint32_t implicit = 0, fixed = 0;
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t in_range = pair_coef[k] != 0.0, is_row = row_of_[nb[k]] >= 0;
      implicit += in_range & is_row;
      fixed += in_range & (1u - is_row);
    }
    off_[r + 1] = implicit + 1;
    fixed_off_[r + 1] = fixed + 1;
  }
  for (std::size_t r = 0; r < nr; ++r) off_[r + 1] += off_[r], fixed_off_[r + 1] += fixed_off_[r];
  col_.resize(off_[nr]), coef_.resize(off_[nr]), fixed_idx_.resize(fixed_off_[nr]), fixed_coef_.resize(fixed_off_[nr]);
#pragma omp parallel for schedule(static)
  for (std::size_t r = 0; r < nr; ++r) {
    const std::size_t i = row_[r];
    std::uint32_t e = off_[r], f = fixed_off_[r];
    double sum = 0;
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const double a = pair_coef[k];
      const std::uint32_t j = nb[k];
      const std::int32_t rj = row_of_[j];
      const std::uint32_t in_range = a != 0.0, is_row = rj >= 0;
      sum += a;
      col_[e] = static_cast<std::uint32_t>(rj), coef_[e] = a;
      fixed_idx_[f] = j, fixed_coef_[f] = a;
      e += in_range & is_row;
      f += in_range & (1u - is_row);
    }
    end_[r] = e, fixed_end_[r] = f;
    sum_[r] = sum;
  }
}

ImplicitSolveStats ImplicitViscosity::solve(Particles& p, double dt) const {
  const std::size_t nr = row_.size();
  ImplicitSolveStats st;
  if (nr == 0) return st;
  auto& [b, x, r, z, d, q] = work_;
  for (auto* v : {&b, &x, &r, &z, &d, &q}) v->resize(nr);
  std::vector<double>&diag = diag_, &m = mass_;
  diag.resize(nr), m.resize(nr);
  const double *vx = p.vx.data(), *vy = p.vy.data(), *vz = p.vz.data();
  const double *gx = p.gvx.data(), *gy = p.gvy.data(), *gz = p.gvz.data();
  // b = v* + dt Σ_fixed a gv_j; first guess one Jacobi sweep from the old velocities (gv).
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < nr; ++k) {
    const std::size_t i = row_[k];
    V3 f{0, 0, 0}, g{0, 0, 0};
    for (std::uint32_t e = fixed_off_[k]; e < fixed_end_[k]; ++e) {
      const std::uint32_t j = fixed_idx_[e];
      f[0] += fixed_coef_[e] * gx[j], f[1] += fixed_coef_[e] * gy[j], f[2] += fixed_coef_[e] * gz[j];
    }
    for (std::uint32_t e = off_[k]; e < end_[k]; ++e) {
      const std::uint32_t j = row_[col_[e]];
      g[0] += coef_[e] * gx[j], g[1] += coef_[e] * gy[j], g[2] += coef_[e] * gz[j];
    }
    diag[k] = 1.0 + dt * sum_[k];
    m[k] = p.mass_kg[i];
    b[k] = {vx[i] + dt * f[0], vy[i] + dt * f[1], vz[i] + dt * f[2]};
    for (int c = 0; c < 3; ++c) x[k][c] = (b[k][c] + dt * g[c]) / diag[k];
  }
  auto apply = [&](const std::vector<V3>& u, std::vector<V3>& out) {
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < nr; ++k) {
      V3 s{0, 0, 0};
      for (std::uint32_t e = off_[k]; e < end_[k]; ++e) {
        const V3& uj = u[col_[e]];
        s[0] += coef_[e] * uj[0], s[1] += coef_[e] * uj[1], s[2] += coef_[e] * uj[2];
      }
      for (int c = 0; c < 3; ++c) out[k][c] = diag[k] * u[k][c] - dt * s[c];
    }
  };
  // Mass-weighted sums of the three components; serial, so the result does not depend on the
  // thread count (the rows are the cell's particles, a few thousand).
  auto dot = [&](const std::vector<V3>& u, const std::vector<V3>& w) {
    double s0 = 0, s1 = 0, s2 = 0;
    for (std::size_t k = 0; k < nr; ++k) s0 += m[k] * u[k][0] * w[k][0], s1 += m[k] * u[k][1] * w[k][1], s2 += m[k] * u[k][2] * w[k][2];
    return V3{s0, s1, s2};
  };
  apply(x, q);
  for (std::size_t k = 0; k < nr; ++k)
    for (int c = 0; c < 3; ++c) {
      r[k][c] = b[k][c] - q[k][c];
      z[k][c] = r[k][c] / diag[k];
    }
  d = z;
  const V3 bb = dot(b, b);
  V3 rz = dot(r, z), rr = dot(r, r);
  auto residual = [&] {
    double worst = 0;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, bb[c] > 0 ? std::sqrt(rr[c] / bb[c]) : std::sqrt(rr[c]));
    return worst;
  };
  // A velocity floor: a component with ‖b‖ = 0 (a still fluid) converges at ‖r‖ ≈ 0.
  const double vmax2 = std::max({bb[0], bb[1], bb[2]});
  auto done = [&] {
    for (int c = 0; c < 3; ++c)
      if (rr[c] > tol_ * tol_ * std::max(bb[c], 1e-24 * vmax2) && rr[c] > 0) return false;
    return true;
  };
  int it = 0;
  for (; it < max_it_ && !done(); ++it) {
    apply(d, q);
    const V3 dq = dot(d, q);
    V3 alpha{};
    for (int c = 0; c < 3; ++c) alpha[c] = dq[c] > 0 ? rz[c] / dq[c] : 0.0;
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < nr; ++k)
      for (int c = 0; c < 3; ++c) {
        x[k][c] += alpha[c] * d[k][c];
        r[k][c] -= alpha[c] * q[k][c];
        z[k][c] = r[k][c] / diag[k];
      }
    const V3 rz_new = dot(r, z);
    rr = dot(r, r);
    for (int c = 0; c < 3; ++c) {
      const double beta = rz[c] > 0 ? rz_new[c] / rz[c] : 0.0;
      for (std::size_t k = 0; k < nr; ++k) d[k][c] = z[k][c] + beta * d[k][c];
    }
    rz = rz_new;
  }
  st.iterations = it;
  st.residual = residual();
  if (!done() || !std::isfinite(st.residual))
    throw NumericalError("implicit viscosity", -1,
                         "conjugate gradients left a residual of " + std::to_string(st.residual) + " after " +
                             std::to_string(it) + " iterations");
  // The reaction on the explicit non-wall neighbours, m_j a_ji = m_i a_ij: serial, as rows share
  // neighbours.
  for (std::size_t k = 0; k < nr; ++k) {
    for (std::uint32_t e = fixed_off_[k]; e < fixed_end_[k]; ++e) {
      const std::uint32_t j = fixed_idx_[e];
      if (p.phase[j] == Phase::Wall) continue;
      const double w = dt * fixed_coef_[e] * m[k] / p.mass_kg[j];
      p.vx[j] += w * (x[k][0] - gx[j]), p.vy[j] += w * (x[k][1] - gy[j]), p.vz[j] += w * (x[k][2] - gz[j]);
    }
  }
  // The new velocity is v* plus the pair forces evaluated at the solution x, i.e. x + (b − A x):
  // every pair force antisymmetric whatever the residual, so Σ m v changes only by round-off.
  apply(x, q);
  for (std::size_t k = 0; k < nr; ++k) {
    const std::size_t i = row_[k];
    p.vx[i] = x[k][0] + b[k][0] - q[k][0], p.vy[i] = x[k][1] + b[k][1] - q[k][1], p.vz[i] = x[k][2] + b[k][2] - q[k][2];
  }
  return st;
}

}  // namespace pcrit::sph
