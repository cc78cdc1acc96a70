#include "solver/sph/particles.hpp"

namespace pcrit::sph {

std::uint32_t Particles::add(const Vec3& pos, const Vec3& vel, double mass, double rho, double mu, Phase ph) {
  const auto new_id = static_cast<std::uint32_t>(size());
  x.push_back(pos.x()), y.push_back(pos.y()), z.push_back(pos.z());
  vx.push_back(vel.x()), vy.push_back(vel.y()), vz.push_back(vel.z());
  mass_kg.push_back(mass), rho_kg_per_m3.push_back(rho), p_pa.push_back(0.0), mu_pa_s.push_back(mu);
  phase.push_back(ph);
  id.push_back(new_id);
  index_of_id.push_back(new_id);
  for (auto* v : {&ax, &ay, &az, &drho_dt, &fx_ext, &fy_ext, &fz_ext, &grad_rho_x, &grad_rho_y, &grad_rho_z})
    v->push_back(0.0);
  gvx.push_back(vel.x()), gvy.push_back(vel.y()), gvz.push_back(vel.z());
  return new_id;
}

namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::vector<T>& tmp) {
  tmp.resize(v.size());
  for (std::size_t i = 0; i < order.size(); ++i) tmp[i] = v[order[i]];
  v.swap(tmp);
}
}  // namespace

void Particles::permute(const std::vector<std::uint32_t>& order) {
  std::vector<double> tmp;
  for (auto* v : {&x, &y, &z, &vx, &vy, &vz, &mass_kg, &rho_kg_per_m3, &p_pa, &mu_pa_s, &ax, &ay, &az, &drho_dt,
                  &fx_ext, &fy_ext, &fz_ext, &gvx, &gvy, &gvz, &grad_rho_x, &grad_rho_y, &grad_rho_z})
    apply(*v, order, tmp);
  std::vector<Phase> tp;
  apply(phase, order, tp);
  std::vector<std::uint32_t> ti;
  apply(id, order, ti);
  for (std::size_t i = 0; i < id.size(); ++i) index_of_id[id[i]] = static_cast<std::uint32_t>(i);
}

std::size_t Particles::count(PhaseMask mask) const {
  std::size_t n = 0;
  for (Phase p : phase) n += in_mask(p, mask);
  return n;
}

}  // namespace pcrit::sph
