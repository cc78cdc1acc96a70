#include "solver/sph/fluid_solver.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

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
      nl_(domain, 2.0 * settings.h_m, settings.skin_over_h * settings.h_m) {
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
  const bool extrapolate = static_cast<bool>(s_.wall_sdf) && s_.wall_velocity != WallVelocity::Adami;
  const bool quadratic = extrapolate && s_.wall_velocity == WallVelocity::Quadratic;
  if (extrapolate) {
    // Wall particles do not move: their depth is recomputed only after a re-sort.
    const bool all = !wall_depth_valid_ || wall_dist_.size() != n;
    wall_dist_.resize(n);
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (all || p_.phase[i] != Phase::Wall) wall_dist_[i] = std::abs(s_.wall_sdf(p_.position(i)));
    wall_depth_valid_ = true;
  }
  const double* __restrict dist = wall_dist_.data();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p_.phase[i] != Phase::Wall) {
      p_.gvx[i] = p_.vx[i], p_.gvy[i] = p_.vy[i], p_.gvz[i] = p_.vz[i];
      continue;
    }
    double sw = 0, spw = 0, srw = 0, svx = 0, svy = 0, svz = 0;
    // Moments for the fit u(s) = α s + β s² of the fluid velocity (relative to the wall's)
    // against the fluid's distance s from the wall.
    double s1 = 0, s2 = 0, s3 = 0, s4 = 0, bx1 = 0, by1 = 0, bz1 = 0, bx2 = 0, by2 = 0, bz2 = 0;
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];  // non-wall by construction of the list
      double rx = x[i] - x[j], ry = y[i] - y[j], rz = z[i] - z[j];
      rx -= Lx * std::nearbyint(rx * ix), ry -= Ly * std::nearbyint(ry * iy), rz -= Lz * std::nearbyint(rz * iz);
      const double w = kernel_.value(std::sqrt(rx * rx + ry * ry + rz * rz));
      sw += w;
      spw += p_.p_pa[j] * w;
      srw += rho[j] * (gx * rx + gy * ry + gz * rz) * w;  // (g − a_w)·ρ_f r_wf, a_w = 0
      const double ux = p_.vx[j] - p_.vx[i], uy = p_.vy[j] - p_.vy[i], uz = p_.vz[j] - p_.vz[i];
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

void FluidSolver::compute_density_gradient() {
  const std::size_t n = p_.size();
  grad_rho_.resize(n);
  const auto* __restrict off = nl_.offsets().data();
  const auto* __restrict nb = nl_.neighbours().data();
  const double Lx = domain_.period(0), Ly = domain_.period(1), Lz = domain_.period(2);
  const double ix = domain_.inv_period(0), iy = domain_.inv_period(1), iz = domain_.inv_period(2);
  const double inv_h = kernel_.inv_h, c5 = -5.0 * kernel_.alpha * inv_h * inv_h;
  const double* __restrict x = p_.x.data();
  const double* __restrict y = p_.y.data();
  const double* __restrict z = p_.z.data();
  const double* __restrict m = p_.mass_kg.data();
  const double* __restrict rho = p_.rho_kg_per_m3.data();
  const Phase* __restrict ph = p_.phase.data();
  const bool skip_membrane_walls = !s_.membrane_wall_pairs;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ph[i] == Phase::Wall) continue;
    const double xi = x[i], yi = y[i], zi = z[i], rhoi = rho[i];
    double bxx = 0, byy = 0, bzz = 0, bxy = 0, bxz = 0, byz = 0, gx = 0, gy = 0, gz = 0;
    const bool skip_walls = skip_membrane_walls && ph[i] == Phase::Membrane;
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];
      if (skip_walls && ph[j] == Phase::Wall) continue;
      double rx = xi - x[j], ry = yi - y[j], rz = zi - z[j];
      rx -= Lx * std::nearbyint(rx * ix), ry -= Ly * std::nearbyint(ry * iy), rz -= Lz * std::nearbyint(rz * iz);
      const double t = std::max(0.0, 1.0 - 0.5 * inv_h * std::sqrt(rx * rx + ry * ry + rz * rz));
      const double vf = m[j] / rho[j] * c5 * t * t * t;  // V_j F, ∇_iW_ij = F r_ij
      const double f = -vf;                               // (x_j − x_i) ⊗ ∇_iW_ij = −F r r^T
      bxx += f * rx * rx, byy += f * ry * ry, bzz += f * rz * rz;
      bxy += f * rx * ry, bxz += f * rx * rz, byz += f * ry * rz;
      // Density gradient within the particle's own phase (and the walls, which mirror its pressure):
      // the jump across the membrane is not a gradient to diffuse.
      if (ph[j] == ph[i] || ph[j] == Phase::Wall) {
        const double dv = vf * (rho[j] - rhoi);
        gx += dv * rx, gy += dv * ry, gz += dv * rz;
      }
    }
    // Inverse of the symmetric 3×3 by cofactors (det = 1 on a full lattice support); identity
    // where B is near singular (a particle with most of its support empty).
    const double cxx = byy * bzz - byz * byz, cxy = bxz * byz - bxy * bzz, cxz = bxy * byz - bxz * byy;
    const double det = bxx * cxx + bxy * cxy + bxz * cxz;
    std::array<double, 6> b{1, 1, 1, 0, 0, 0};  // xx, yy, zz, xy, xz, yz
    if (det > 0.1) {
      const double id = 1.0 / det;
      b = {cxx * id, (bxx * bzz - bxz * bxz) * id, (bxx * byy - bxy * bxy) * id,
           cxy * id, cxz * id, (bxy * bxz - bxx * byz) * id};
    }
    grad_rho_[i] = {b[0] * gx + b[3] * gy + b[4] * gz, b[3] * gx + b[1] * gy + b[5] * gz,
                    b[4] * gx + b[5] * gy + b[2] * gz};
  }
}

void FluidSolver::compute_rates() {
  const std::size_t n = p_.size();
  if (s_.density_diffusion > 0) compute_density_gradient();
  const auto* __restrict off = nl_.offsets().data();
  const auto* __restrict nb = nl_.neighbours().data();
  const Vec3 g = body_factor_ * s_.body_accel_m_per_s2;
  const double Lx = domain_.period(0), Ly = domain_.period(1), Lz = domain_.period(2);
  const double ix = domain_.inv_period(0), iy = domain_.inv_period(1), iz = domain_.inv_period(2);
  const double eta2 = 0.01 * s_.h_m * s_.h_m;  // Morris et al. (1997): keeps 1/(r² + η²) finite
  const double inv_h = kernel_.inv_h, c5 = -5.0 * kernel_.alpha * inv_h * inv_h;
  const double visc_norm = visc_norm_;
  const double delta_hc = s_.density_diffusion * s_.h_m * s_.sound_speed_m_per_s;
  const double* __restrict x = p_.x.data();
  const double* __restrict y = p_.y.data();
  const double* __restrict z = p_.z.data();
  const double* __restrict vx = p_.vx.data();
  const double* __restrict vy = p_.vy.data();
  const double* __restrict vz = p_.vz.data();
  const double* __restrict gvx = p_.gvx.data();
  const double* __restrict gvy = p_.gvy.data();
  const double* __restrict gvz = p_.gvz.data();
  const double* __restrict m = p_.mass_kg.data();
  const double* __restrict rho = p_.rho_kg_per_m3.data();
  const double* __restrict pr = p_.p_pa.data();
  const double* __restrict mu = p_.mu_pa_s.data();
  const Phase* __restrict ph = p_.phase.data();
  const bool skip_membrane_walls = !s_.membrane_wall_pairs;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (ph[i] == Phase::Wall) continue;
    const double xi = x[i], yi = y[i], zi = z[i];
    const double vxi = vx[i], vyi = vy[i], vzi = vz[i];
    const double rhoi = rho[i], pi_over = pr[i] / (rhoi * rhoi), mui = mu[i];
    double axi = 0, ayi = 0, azi = 0, dr = 0, diff = 0;
    const bool skip_walls = skip_membrane_walls && ph[i] == Phase::Membrane;
    const bool diffuse = delta_hc > 0 && (ph[i] == Phase::Plasma || ph[i] == Phase::Cytoplasm);
    for (std::uint32_t k = off[i]; k < off[i + 1]; ++k) {
      const std::uint32_t j = nb[k];
      if (skip_walls && ph[j] == Phase::Wall) continue;
      double rx = xi - x[j], ry = yi - y[j], rz = zi - z[j];
      rx -= Lx * std::nearbyint(rx * ix), ry -= Ly * std::nearbyint(ry * iy), rz -= Lz * std::nearbyint(rz * iz);
      const double r2 = rx * rx + ry * ry + rz * rz;
      const double t = std::max(0.0, 1.0 - 0.5 * inv_h * std::sqrt(r2));
      const double F = c5 * t * t * t;  // (dW/dr)/r, zero beyond 2h
      const double rhoj = rho[j], mj = m[j];
      // Momentum-conserving pressure gradient: −Σ m_j (p_i/ρ_i² + p_j/ρ_j²) ∇_i W_ij.
      const double fp = -mj * (pi_over + pr[j] / (rhoj * rhoj)) * F;
      // Morris et al. (1997) viscosity with the harmonic mean 2μ_iμ_j/(μ_i+μ_j) between phases;
      // a wall takes the viscosity of the fluid it touches.
      const double muj = ph[j] == Phase::Wall ? mui : mu[j];
      const double muij = 2.0 * mui * muj / (mui + muj);
      const double fv = visc_norm * mj * 2.0 * muij / (rhoi * rhoj) * F * r2 / (r2 + eta2);
      axi += fp * rx + fv * (vxi - gvx[j]);
      ayi += fp * ry + fv * (vyi - gvy[j]);
      azi += fp * rz + fv * (vzi - gvz[j]);
      // Continuity: walls move with their own (prescribed) velocity.
      const double fd = mj / rhoj * F;
      dr += fd * ((vxi - vx[j]) * rx + (vyi - vy[j]) * ry + (vzi - vz[j]) * rz);
      // δ-SPH (Antuono et al. 2010): ψ_ij = 2 [ρ_j − ρ_i − ½(∇ρ_i + ∇ρ_j)·(x_j − x_i)] (x_j − x_i)/r²,
      // so ψ_ij·∇_iW_ij = −2 [ρ_j − ρ_i + ½(∇ρ_i + ∇ρ_j)·r_ij] F: zero for a linear density field,
      // so it damps particle-scale noise but not the smooth pressure field of the flow. Within one
      // fluid phase only: across the membrane it would bleed off the pressure jump the membrane holds.
      if (diffuse && ph[j] == ph[i]) {
        const auto& gi = grad_rho_[i];
        const auto& gj = grad_rho_[j];
        const double lin = 0.5 * ((gi[0] + gj[0]) * rx + (gi[1] + gj[1]) * ry + (gi[2] + gj[2]) * rz);
        diff -= 2.0 * fd * (rhoj - rhoi + lin);
      }
    }
    const double inv_mi = 1.0 / m[i];
    p_.ax[i] = axi + g.x() + p_.fx_ext[i] * inv_mi;
    p_.ay[i] = ayi + g.y() + p_.fy_ext[i] * inv_mi;
    p_.az[i] = azi + g.z() + p_.fz_ext[i] * inv_mi;
    p_.drho_dt[i] = rhoi * dr + delta_hc * diff;
  }
}

void FluidSolver::integrate(double dt, PhaseMask phases) {
  const std::size_t n = p_.size();
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const Phase ph = p_.phase[i];
    if (ph == Phase::Wall) continue;
    p_.rho_kg_per_m3[i] += dt * p_.drho_dt[i];
    if (!in_mask(ph, phases)) continue;
    p_.vx[i] += dt * p_.ax[i], p_.vy[i] += dt * p_.ay[i], p_.vz[i] += dt * p_.az[i];
    p_.x[i] += dt * p_.vx[i], p_.y[i] += dt * p_.vy[i], p_.z[i] += dt * p_.vz[i];
  }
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

double FluidSolver::max_viscosity_pa_s() const {
  double m = 0;
  for (std::size_t i = 0; i < p_.size(); ++i)
    if (p_.phase[i] != Phase::Wall) m = std::max(m, p_.mu_pa_s[i]);
  return m;
}

TimeStepLimits FluidSolver::time_step_limits() const {
  const double h = s_.h_m;
  TimeStepLimits l;
  l.acoustic_s = 0.25 * h / (s_.sound_speed_m_per_s + max_speed_m_per_s());
  l.viscous_s = 0.125 * h * h * s_.rho0_kg_per_m3 / max_viscosity_pa_s();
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
