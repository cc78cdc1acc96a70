#include "solver/sph/fluid_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace pcrit::sph {

namespace {
// Smallest det/(s2 s4) of the wall fit (0 for one distance, 1 for none shared): below it the
// fluid seen spans too narrow a band of distances for a stable quadratic.
constexpr double kMinFitDeterminant = 0.05;
}  // namespace

double TimeStepLimits::dt_s() const { return std::min({acoustic_s, viscous_s, force_s}); }

std::string TimeStepLimits::limiting() const {
  const double dt = dt_s();
  if (dt == viscous_s) return "viscous";
  if (dt == acoustic_s) return "acoustic";
  return "force";
}

FluidSolver::FluidSolver(const Domain& domain, Particles particles, const SphSettings& settings)
    : domain_(domain),
      p_(std::move(particles)),
      s_(settings),
      kernel_(settings.h_m),
      nl_(domain, 2.0 * settings.h_m, settings.skin_over_h * settings.h_m),
      implicit_(settings.implicit_viscosity) {
  nl_.update(p_, true);
  wall_dist_.assign(p_.size(), 0.0);
  const Vec3 d = s_.lattice_spacing_m;
  if (d.minCoeff() > 0) {
    const double eta2 = 0.01 * s_.h_m * s_.h_m, vol = d.prod();
    int n[3];
    for (int a = 0; a < 3; ++a) n[a] = static_cast<int>(std::ceil(kernel_.support_m() / d[a]));
    double m2 = 0;
    for (int i = -n[0]; i <= n[0]; ++i)
      for (int j = -n[1]; j <= n[1]; ++j)
        for (int k = -n[2]; k <= n[2]; ++k) {
          const double r2 = i * i * d[0] * d[0] + j * j * d[1] * d[1] + k * k * d[2] * d[2];
          m2 += vol * kernel_.grad_over_r(std::sqrt(r2)) * r2 * r2 / (r2 + eta2);
        }
    visc_norm_ = -3.0 / m2;
  }
  equation_of_state();
  extrapolate_walls();
}

bool FluidSolver::update_neighbours(bool force) {
  const bool rebuilt = nl_.update(p_, force);
  if (rebuilt) wall_depth_valid_ = false;  // the Morton re-sort moved wall particles in the arrays
  return rebuilt;
}

void FluidSolver::equation_of_state() {
  const std::size_t n = p_.size();
  const double c2 = s_.sound_speed_m_per_s * s_.sound_speed_m_per_s;
  const double rho0 = s_.rho0_kg_per_m3, pb = s_.background_pressure_pa;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (p_.phase[i] != Phase::Wall) p_.p_pa[i] = c2 * (p_.rho_kg_per_m3[i] - rho0) + pb;
  if (!s_.membrane_pressure_from_fluid) return;
  const auto& off = nl_.offsets();
  const auto& nb = nl_.neighbours();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.phase[i] != Phase::Membrane) continue;
    double sw = 0, spw = 0;
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];
      if (p_.phase[j] != Phase::Plasma && p_.phase[j] != Phase::Cytoplasm) continue;
      const double rx = domain_.min_image(0, p_.x[i] - p_.x[j]), ry = domain_.min_image(1, p_.y[i] - p_.y[j]),
                   rz = domain_.min_image(2, p_.z[i] - p_.z[j]);
      const double w = kernel_.value(std::sqrt(rx * rx + ry * ry + rz * rz));
      sw += w, spw += w * p_.p_pa[j];
    }
    if (sw <= 0) continue;
    p_.p_pa[i] = spw / sw;
    p_.rho_kg_per_m3[i] = rho0 + (p_.p_pa[i] - pb) / c2;
  }
}

double FluidSolver::fluid_wall_distance_m(std::size_t i) {
  if (!s_.wall_side_sdf) return std::abs(s_.wall_sdf(p_.position(i)));
  // The same expression as the funnel's sdf, so the distance is the same number either way.
  const double slab = std::abs(p_.z[i]) - s_.wall_slab_half_thickness_m;
  SideDistance& c = side_dist_[p_.id[i]];
  if (slab <= 0.0 && c.abs_m >= 0.0) {
    // Still inside the outline, and at least as far from its walls as from the slab's faces.
    const double dx = domain_.min_image(0, p_.x[i] - c.x), dy = p_.y[i] - c.y, dz = p_.z[i] - c.z;
    // 1e-12 m covers the rounding of the stored distance (≈ 1e-22 m at these sizes).
    if (c.abs_m - std::sqrt(dx * dx + dy * dy + dz * dz) - 1e-12 >= -slab) return std::abs(slab);
  }
  const double side = s_.wall_side_sdf(p_.position(i));
  c = {side < 0.0 ? -side : -1.0, p_.x[i], p_.y[i], p_.z[i]};  // an anchor only inside the outline
  if (side <= 0.0 && slab <= 0.0) return std::abs(std::max(side, slab));
  return std::abs(s_.wall_sdf(p_.position(i)));  // outside the fluid: the corner formula
}

void FluidSolver::extrapolate_walls() {
  const std::size_t n = p_.size();
  const auto& off = nl_.offsets();
  const auto& nb = nl_.neighbours();
  const double c2 = s_.sound_speed_m_per_s * s_.sound_speed_m_per_s;
  const double rho0 = s_.rho0_kg_per_m3, pb = s_.background_pressure_pa;
  const Vec3 g = body_factor_ * s_.body_accel_m_per_s2;
  const double gx = g.x(), gy = g.y(), gz = g.z();
  const double Lx = domain_.period(0), Ly = domain_.period(1), Lz = domain_.period(2);
  const double ix = domain_.inv_period(0), iy = domain_.inv_period(1), iz = domain_.inv_period(2);
  const double* __restrict x = p_.x.data();
  const double* __restrict y = p_.y.data();
  const double* __restrict z = p_.z.data();
  const double* __restrict rho = p_.rho_kg_per_m3.data();
  const double* __restrict pr = p_.p_pa.data();  // read for fluid j only; walls' entries written below
  const double* __restrict vx = p_.vx.data();
  const double* __restrict vy = p_.vy.data();
  const double* __restrict vz = p_.vz.data();
  const bool extrapolate = static_cast<bool>(s_.wall_sdf) && s_.wall_velocity != WallVelocity::Adami;
  const bool quadratic = extrapolate && s_.wall_velocity == WallVelocity::Quadratic;
  if (extrapolate) {
    // Wall particles do not move: their depth is recomputed only after a re-sort.
    const bool all = !wall_depth_valid_ || wall_dist_.size() != n;
    wall_dist_.resize(n);
    if (s_.wall_side_sdf && side_dist_.size() < n)
      side_dist_.resize(1 + *std::max_element(p_.id.begin(), p_.id.end()));
#pragma omp parallel for schedule(dynamic, 256)
    for (std::size_t i = 0; i < n; ++i) {
      if (p_.phase[i] != Phase::Wall)
        wall_dist_[i] = fluid_wall_distance_m(i);
      else if (all)
        wall_dist_[i] = std::abs(s_.wall_sdf(p_.position(i)));
    }
    wall_depth_valid_ = true;
  }
  const double* __restrict dist = wall_dist_.data();
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.phase[i] != Phase::Wall) {
      p_.gvx[i] = p_.vx[i], p_.gvy[i] = p_.vy[i], p_.gvz[i] = p_.vz[i];
      continue;
    }
    double sw = 0, spw = 0, srw = 0, svx = 0, svy = 0, svz = 0;
    // Moments for the fit u(s) = α s + β s² of the fluid velocity (relative to the wall's)
    // against the fluid's distance s from the wall.
    double s1 = 0, s2 = 0, s3 = 0, s4 = 0, bx1 = 0, by1 = 0, bz1 = 0, bx2 = 0, by2 = 0, bz2 = 0;
    const double vxi = vx[i], vyi = vy[i], vzi = vz[i];
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];  // non-wall by construction of the list
      double rx = x[i] - x[j], ry = y[i] - y[j], rz = z[i] - z[j];
      rx -= Lx * std::nearbyint(rx * ix), ry -= Ly * std::nearbyint(ry * iy), rz -= Lz * std::nearbyint(rz * iz);
      const double w = kernel_.value(std::sqrt(rx * rx + ry * ry + rz * rz));
      sw += w;
      spw += pr[j] * w;
      srw += rho[j] * (gx * rx + gy * ry + gz * rz) * w;  // (g − a_w)·ρ_f r_wf, a_w = 0
      const double ux = vx[j] - vxi, uy = vy[j] - vyi, uz = vz[j] - vzi;
      svx += ux * w, svy += uy * w, svz += uz * w;
      const double sj = dist[j], ws = w * sj, ws2 = ws * sj;
      s1 += ws, s2 += ws * sj, s3 += ws2 * sj, s4 += ws2 * sj * sj;
      bx1 += ws * ux, by1 += ws * uy, bz1 += ws * uz;
      bx2 += ws2 * ux, by2 += ws2 * uy, bz2 += ws2 * uz;
    }
    // Adami et al. (2012) Eq. (27): p_w = (Σ p_f W + (g − a_w)·Σ ρ_f r_wf W) / Σ W.
    const double pw = sw > 0 ? (spw + srw) / sw : pb;
    p_.p_pa[i] = pw;
    p_.rho_kg_per_m3[i] = rho0 + (pw - pb) / c2;  // inverse of the equation of state
    const double inv = sw > 0 ? 1.0 / sw : 0.0;
    double gux = -svx * inv, guy = -svy * inv, guz = -svz * inv;  // Adami Eq. (22): 2 v_w − ṽ
    const double det = s2 * s4 - s3 * s3;
    if (extrapolate && sw > 0 && s1 > 0) {
      // Linear mirror −(d_w/s̄) ṽ, s̄ = Σ W s / Σ W the kernel-weighted mean distance of the fluid
      // seen: exact for a linear profile (ṽ = α s̄). The r.m.s. distance used before (≥ s̄) left
      // a slip: duct at 10 across +4.00 % → +3.54 %, plane +2.86 % → +2.43 % (tests/slow).
      // Capped (SphSettings::max_mirror_ratio, why there).
      const double ratio = std::min(s_.max_mirror_ratio, dist[i] * sw / s1);
      gux *= ratio, guy *= ratio, guz *= ratio;
    }
    if (quadratic && sw > 0 && det > kMinFitDeterminant * s2 * s4) {
      // No-slip profile continued into the wall: u(−d_w) = −α d_w + β d_w², exact for the
      // parabolic near-wall profile of a viscous flow (Morris et al. 1997 mirror the fluid
      // velocity linearly; the quadratic term removes the slip that leaves at low resolution).
      // Bounded to [1, 2] × the linear mirror: an unbounded fit amplifies the noise of the
      // staircase walls of the taper into a density blow-up.
      const double dw = dist[i];
      auto ghost = [&](double b1, double b2, double lin) {
        const double alpha = (b1 * s4 - b2 * s3) / det, beta = (s2 * b2 - s3 * b1) / det;
        const double q = -alpha * dw + beta * dw * dw;
        return std::clamp(q, std::min(lin, 2.0 * lin), std::max(lin, 2.0 * lin));
      };
      gux = ghost(bx1, bx2, gux), guy = ghost(by1, by2, guy), guz = ghost(bz1, bz2, guz);
    }
    p_.gvx[i] = p_.vx[i] + gux;
    p_.gvy[i] = p_.vy[i] + guy;
    p_.gvz[i] = p_.vz[i] + guz;
  }
}

namespace {
// What one fluid or membrane particle i gathers from its Verlet neighbours in a rate
// evaluation (the loop over i is the caller's). Everything a pair needs from j is a plain
// array, the per-particle quotients (V_j, p_j/ρ_j²) are precomputed and the pair branches are
// selects, so the inner loop vectorises (omp simd, gathers): the only divisions left are the
// two that depend on the pair.
struct PairRates {
  const std::uint32_t* off;
  const std::uint32_t* nb;
  const double *x, *y, *z, *vx, *vy, *vz, *gvx, *gvy, *gvz;
  const double *vol, *rho, *pover, *mu;
  const double* pover_rel;   // (p − p_b)/ρ²: what a pair with a membrane particle in it takes, or pover
  const std::int32_t* kind;  // Phase as int (a 32-bit gather)
  const double *grx, *gry, *grz;  // ∇ρ of the last evaluation (δ-SPH)
  double Lx, Ly, Lz, ix, iy, iz;
  double inv_h, c5, eta2, visc_norm, delta_hc;
  bool skip_membrane_walls;

  struct Out {
    double ax, ay, az, drho_dt;
    double gx, gy, gz;  // kernel-corrected ∇ρ_i (Diffuse only)
  };

  const double* keep;  // Split: 1 for an explicit particle, 0 for an implicit one
  double* coef;        // Store: a_ij of i's list entries, the implicit solve's coefficients

  // Split: the viscous term only between two explicit particles (the rest is ImplicitViscosity's);
  // Store: also write the pair coefficients of i (an implicit particle) for the implicit solve.
  template <bool Diffuse, bool Split, bool Store = false>
  Out operator()(std::size_t i) const {
    constexpr std::int32_t kWall = static_cast<std::int32_t>(Phase::Wall);
    const std::int32_t ki = kind[i];
    const double xi = x[i], yi = y[i], zi = z[i];
    const double vxi = vx[i], vyi = vy[i], vzi = vz[i];
    const double rhoi = rho[i], pi_over = pover[i], pi_rel = pover_rel[i], mui = mu[i];
    constexpr std::int32_t kMembrane = static_cast<std::int32_t>(Phase::Membrane);
    const double visc_i = 2.0 * visc_norm / rhoi;
    const double keep_i = Split ? keep[i] : 1.0;
    // A membrane particle may not see the walls (SphSettings::membrane_wall_pairs).
    const double wall_keep = skip_membrane_walls && ki == static_cast<std::int32_t>(Phase::Membrane) ? 0.0 : 1.0;
    const double gix = Diffuse ? grx[i] : 0.0, giy = Diffuse ? gry[i] : 0.0, giz = Diffuse ? grz[i] : 0.0;
    double axi = 0, ayi = 0, azi = 0, dr = 0, diff = 0;
    double bxx = 0, byy = 0, bzz = 0, bxy = 0, bxz = 0, byz = 0, gx = 0, gy = 0, gz = 0;
#pragma omp simd reduction(+ : axi, ayi, azi, dr, diff, bxx, byy, bzz, bxy, bxz, byz, gx, gy, gz)
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];
      const std::int32_t kj = kind[j];
      const bool wall = kj == kWall;
      double rx = xi - x[j], ry = yi - y[j], rz = zi - z[j];
      rx -= Lx * std::nearbyint(rx * ix), ry -= Ly * std::nearbyint(ry * iy), rz -= Lz * std::nearbyint(rz * iz);
      const double r2 = rx * rx + ry * ry + rz * rz;
      const double t = std::max(0.0, 1.0 - 0.5 * inv_h * std::sqrt(r2));
      const double F = (wall ? wall_keep : 1.0) * c5 * t * t * t;  // (dW/dr)/r, zero beyond 2h
      const double vj = vol[j], rhoj = rho[j];
      // Momentum-conserving pressure gradient: −Σ m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_i W_ij.
      // Pairs with a membrane particle in them may leave out the background pressure (pover_rel).
      const bool rel = ki == kMembrane || kj == kMembrane;
      const double fp = -vj * rhoj * (rel ? pi_rel + pover_rel[j] : pi_over + pover[j]) * F;
      // Morris et al. (1997) viscosity, m_j 2μ_ij/(ρ_i ρ_j) = V_j 2μ_ij/ρ_i, with the harmonic mean
      // μ_ij = 2μ_iμ_j/(μ_i+μ_j) between phases; a wall takes the viscosity of the fluid it touches.
      const double muj = wall ? mui : mu[j];
      const double pair = visc_i * vj * (2.0 * mui * muj / (mui + muj)) * F * r2 / (r2 + eta2);
      const double fv = Split ? keep_i * keep[j] * pair : pair;
      if constexpr (Store) coef[k] = -pair;
      axi += fp * rx + fv * (vxi - gvx[j]);
      ayi += fp * ry + fv * (vyi - gvy[j]);
      azi += fp * rz + fv * (vzi - gvz[j]);
      // Continuity: walls move with their own (prescribed) velocity.
      const double fd = vj * F;
      dr += fd * ((vxi - vx[j]) * rx + (vyi - vy[j]) * ry + (vzi - vz[j]) * rz);
      if constexpr (Diffuse) {
        // B_i = Σ V_j (x_j − x_i) ⊗ ∇_iW_ij = −Σ V_j F r r^T, and Σ V_j (ρ_j − ρ_i) ∇_iW_ij within
        // the particle's own phase and the walls (which mirror its pressure): the jump across the
        // membrane is not a gradient to diffuse.
        bxx -= fd * rx * rx, byy -= fd * ry * ry, bzz -= fd * rz * rz;
        bxy -= fd * rx * ry, bxz -= fd * rx * rz, byz -= fd * ry * rz;
        const bool same = kj == ki;
        const double dv = same || wall ? fd * (rhoj - rhoi) : 0.0;
        gx += dv * rx, gy += dv * ry, gz += dv * rz;
        // δ-SPH (Antuono et al. 2010): ψ_ij = 2 [ρ_j − ρ_i − ½(∇ρ_i + ∇ρ_j)·(x_j − x_i)] (x_j − x_i)/r²,
        // so ψ_ij·∇_iW_ij = −2 [ρ_j − ρ_i + ½(∇ρ_i + ∇ρ_j)·r_ij] F: zero for a linear density field,
        // so it damps particle-scale noise but not the smooth pressure field of the flow. Within
        // one fluid phase only: across the membrane it would bleed off the pressure jump it holds.
        const double lin = 0.5 * ((gix + grx[j]) * rx + (giy + gry[j]) * ry + (giz + grz[j]) * rz);
        diff -= same ? 2.0 * fd * (rhoj - rhoi + lin) : 0.0;
      }
    }
    Out o{axi, ayi, azi, rhoi * dr, 0, 0, 0};
    if constexpr (Diffuse) {
      const bool fluid = ki == static_cast<std::int32_t>(Phase::Plasma) || ki == static_cast<std::int32_t>(Phase::Cytoplasm);
      if (fluid) o.drho_dt += delta_hc * diff;
      // Kernel-corrected ∇ρ_i = B_i⁻¹ Σ_j V_j (ρ_j − ρ_i) ∇_iW_ij (Randles & Libersky 1996). Inverse of
      // the symmetric 3×3 by cofactors (det = 1 on a full lattice support); identity where B is
      // near singular (a particle with most of its support empty).
      const double cxx = byy * bzz - byz * byz, cxy = bxz * byz - bxy * bzz, cxz = bxy * byz - bxz * byy;
      const double det = bxx * cxx + bxy * cxy + bxz * cxz;
      double b[6] = {1, 1, 1, 0, 0, 0};  // xx, yy, zz, xy, xz, yz
      if (det > 0.1) {
        const double id = 1.0 / det;
        b[0] = cxx * id, b[1] = (bxx * bzz - bxz * bxz) * id, b[2] = (bxx * byy - bxy * bxy) * id;
        b[3] = cxy * id, b[4] = cxz * id, b[5] = (bxy * bxz - bxx * byz) * id;
      }
      o.gx = b[0] * gx + b[3] * gy + b[4] * gz;
      o.gy = b[3] * gx + b[1] * gy + b[5] * gz;
      o.gz = b[4] * gx + b[5] * gy + b[2] * gz;
    }
    return o;
  }
};
}  // namespace

void FluidSolver::compute_rates() {
  const std::size_t n = p_.size();
  const bool diffuse = s_.density_diffusion > 0;
  vol_.resize(n), pover_.resize(n), kind_.resize(n);
  const bool relative = !s_.membrane_background_pressure;
  if (relative) pover_rel_.resize(n);
  const double* __restrict m = p_.mass_kg.data();
  const double* __restrict rho = p_.rho_kg_per_m3.data();
  const double* __restrict pr = p_.p_pa.data();
  const double pb = s_.background_pressure_pa;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    vol_[i] = m[i] / rho[i];
    pover_[i] = pr[i] / (rho[i] * rho[i]);
    if (relative) pover_rel_[i] = (pr[i] - pb) / (rho[i] * rho[i]);
    kind_[i] = static_cast<std::int32_t>(p_.phase[i]);
  }
  PairRates pr_{nl_.offsets().data(), nl_.neighbours().data(),
                p_.x.data(), p_.y.data(), p_.z.data(), p_.vx.data(), p_.vy.data(), p_.vz.data(),
                p_.gvx.data(), p_.gvy.data(), p_.gvz.data(),
                vol_.data(), rho, pover_.data(), p_.mu_pa_s.data(), relative ? pover_rel_.data() : pover_.data(), kind_.data(),
                p_.grad_rho_x.data(), p_.grad_rho_y.data(), p_.grad_rho_z.data(),
                domain_.period(0), domain_.period(1), domain_.period(2),
                domain_.inv_period(0), domain_.inv_period(1), domain_.inv_period(2),
                kernel_.inv_h, -5.0 * kernel_.alpha * kernel_.inv_h * kernel_.inv_h,
                0.01 * s_.h_m * s_.h_m,  // Morris et al. (1997): keeps 1/(r² + η²) finite
                visc_norm_, s_.density_diffusion * s_.h_m * s_.sound_speed_m_per_s, !s_.membrane_wall_pairs,
                explicit_.data(), nullptr};
  const bool split = implicit_.phases() != 0;
  if (split) {
    explicit_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      explicit_[i] = p_.phase[i] != Phase::Wall && in_mask(p_.phase[i], implicit_.phases()) ? 0.0 : 1.0;
    pair_coef_.resize(nl_.neighbours().size());
    pr_.keep = explicit_.data();
    pr_.coef = pair_coef_.data();
  }
  // The δ-SPH term of this evaluation uses ∇ρ from the previous one (the new one is written to a
  // second buffer, then swapped in): one pass over the pairs instead of two. ∇ρ is a smooth field
  // that changes by O(dt) between evaluations; a linear field stays exact (still zero diffusion)
  // and the pair term stays antisymmetric, so mass is conserved. Starts from ∇ρ = 0 (ρ = ρ0).
  next_grx_.resize(n), next_gry_.resize(n), next_grz_.resize(n);
  const Vec3 g = body_factor_ * s_.body_accel_m_per_s2;
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.phase[i] == Phase::Wall) {
      next_grx_[i] = next_gry_[i] = next_grz_[i] = 0.0;
      continue;
    }
    PairRates::Out o;
    if (!split)
      o = diffuse ? pr_.operator()<true, false>(i) : pr_.operator()<false, false>(i);
    else if (explicit_[i] > 0)
      o = diffuse ? pr_.operator()<true, true>(i) : pr_.operator()<false, true>(i);
    else
      o = diffuse ? pr_.operator()<true, true, true>(i) : pr_.operator()<false, true, true>(i);
    const double inv_mi = 1.0 / m[i];
    p_.ax[i] = o.ax + g.x() + p_.fx_ext[i] * inv_mi;
    p_.ay[i] = o.ay + g.y() + p_.fy_ext[i] * inv_mi;
    p_.az[i] = o.az + g.z() + p_.fz_ext[i] * inv_mi;
    p_.drho_dt[i] = o.drho_dt;
    next_grx_[i] = o.gx, next_gry_[i] = o.gy, next_grz_[i] = o.gz;
  }
  p_.grad_rho_x.swap(next_grx_), p_.grad_rho_y.swap(next_gry_), p_.grad_rho_z.swap(next_grz_);
  if (split) implicit_.assemble(p_, nl_, pair_coef_);
}

void FluidSolver::integrate(double dt, PhaseMask phases) {
  const std::size_t n = p_.size();
  // With implicit phases: every force but the implicit viscous part, then the implicit solve, then
  // the positions with the new velocities (symplectic Euler either way).
  const bool implicit = implicit_.phases() != 0;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Phase ph = p_.phase[i];
    if (ph == Phase::Wall) continue;
    p_.rho_kg_per_m3[i] += dt * p_.drho_dt[i];
    if (!in_mask(ph, phases)) continue;
    p_.vx[i] += dt * p_.ax[i], p_.vy[i] += dt * p_.ay[i], p_.vz[i] += dt * p_.az[i];
    if (!implicit) p_.x[i] += dt * p_.vx[i], p_.y[i] += dt * p_.vy[i], p_.z[i] += dt * p_.vz[i];
  }
  if (!implicit) return;
  implicit_stats_ = implicit_.solve(p_, dt);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i)
    if (p_.phase[i] != Phase::Wall && in_mask(p_.phase[i], phases))
      p_.x[i] += dt * p_.vx[i], p_.y[i] += dt * p_.vy[i], p_.z[i] += dt * p_.vz[i];
}

void FluidSolver::step(double dt) {
  update_neighbours();
  equation_of_state();
  extrapolate_walls();
  compute_rates();
  integrate(dt, kFluidPhases);
}

double FluidSolver::max_speed_m_per_s() const {
  double v2 = 0;
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) reduction(max : v2)
  for (std::size_t i = 0; i < n; ++i)
    if (p_.phase[i] != Phase::Wall)
      v2 = std::max(v2, p_.vx[i] * p_.vx[i] + p_.vy[i] * p_.vy[i] + p_.vz[i] * p_.vz[i]);
  return std::sqrt(v2);
}

double FluidSolver::max_accel_m_per_s2() const {
  double a2 = 0;
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) reduction(max : a2)
  for (std::size_t i = 0; i < n; ++i)
    if (p_.phase[i] != Phase::Wall)
      a2 = std::max(a2, p_.ax[i] * p_.ax[i] + p_.ay[i] * p_.ay[i] + p_.az[i] * p_.az[i]);
  return std::sqrt(a2);
}

double FluidSolver::min_density_kg_per_m3() const {
  double r = std::numeric_limits<double>::infinity();
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static) reduction(min : r)
  for (std::size_t i = 0; i < n; ++i)
    if (p_.phase[i] != Phase::Wall) r = std::min(r, p_.rho_kg_per_m3[i]);
  return r;
}

double FluidSolver::explicit_pair_viscosity_pa_s() const {
  const PhaseMask imp = implicit_.phases();
  double all = 0, expl = 0;
  for (std::size_t i = 0; i < p_.size(); ++i) {
    if (p_.phase[i] == Phase::Wall) continue;
    all = std::max(all, p_.mu_pa_s[i]);
    if (!in_mask(p_.phase[i], imp)) expl = std::max(expl, p_.mu_pa_s[i]);
  }
  if (imp == 0) return all;
  return expl > 0 ? 2.0 * expl * all / (expl + all) : 0.0;  // the harmonic mean grows with either
}

TimeStepLimits FluidSolver::time_step_limits() const {
  const double h = s_.h_m;
  TimeStepLimits l;
  l.acoustic_s = 0.25 * h / (s_.sound_speed_m_per_s + max_speed_m_per_s());
  // Morris et al. (1997): dt ≤ 0.125 h²/ν. The viscous rate of particle i goes as μ/ρ_i, so ν is
  // taken at the lowest density, never above ρ0. A membrane particle at a fold fell to 0.44 ρ0;
  // with ρ0 here it then shook at 50 mm/s in place until the Mach guard, and with the lowest
  // density the same run blocks cleanly (docs/results.md).
  // With implicit phases the bound holds for the explicit particles alone, whose stiffest pair is
  // the harmonic mean of their viscosity with the largest (explicit_pair_viscosity_pa_s).
  const double mu = explicit_pair_viscosity_pa_s();
  l.viscous_s = mu > 0 ? 0.125 * h * h * std::min(s_.rho0_kg_per_m3, min_density_kg_per_m3()) / mu
                       : std::numeric_limits<double>::infinity();
  const double a = std::max(max_accel_m_per_s2(), (body_factor_ * s_.body_accel_m_per_s2).norm());
  l.force_s = a > 0 ? 0.25 * std::sqrt(h / a) : std::numeric_limits<double>::infinity();
  return l;
}

Vec3 FluidSolver::momentum() const {
  Vec3 s = Vec3::Zero();  // serial: the same sum in the same order on every run
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.phase[i] != Phase::Wall) s += p_.mass_kg[i] * p_.velocity(i);
  return s;
}

std::size_t FluidSolver::interactions_per_step() const { return nl_.count_within(p_, kernel_.support_m()); }

}  // namespace pcrit::sph
