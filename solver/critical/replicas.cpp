#include "solver/critical/replicas.hpp"

#include <cmath>

namespace pcrit {

double replica_rotation_deg(int k, int count) { return 90.0 * k / count; }

ReplicatedCritical critical_pressure_replicas(const Scene& scene, const CriticalOptions& options,
                                              const EvaluatorFactory& factory, int count,
                                              const EvaluationCallback& on_evaluation) {
  ReplicatedCritical r;
  CriticalOptions o = options;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < count; ++k) {
    const double turn = replica_rotation_deg(k, count);
    r.rotation_deg.push_back(turn);
    Scene turned = scene;
    turned.cell_turn_deg += turn;
    r.runs.push_back(critical_pressure(turned, o, factory, on_evaluation));
    const CriticalResult& c = r.runs.back();
    if (!c.converged) continue;
    ++r.converged;
    sum += c.dp_c_pa;
    sum2 += c.dp_c_pa * c.dp_c_pa;
    if (r.converged == 1) {  // the others start from it
      o.initial_guess_pa = nullptr;
      o.initial_from_scaling = false;
      o.bisection.initial_dp_pa = c.dp_c_pa;
      o.bisection.expand_factor = 1.25;
    }
  }
  const double n = r.converged;
  if (n > 0) r.mean_pa = sum / n;
  if (n > 1) {
    r.sd_pa = std::sqrt(std::max(0.0, (sum2 - n * r.mean_pa * r.mean_pa) / (n - 1)));
    r.error_pa = r.sd_pa / std::sqrt(n);
  }
  return r;
}

nlohmann::json to_json(const ReplicatedCritical& r) {
  nlohmann::json runs = nlohmann::json::array();
  for (std::size_t k = 0; k < r.runs.size(); ++k) {
    const CriticalResult& c = r.runs[k];
    runs.push_back({{"rotation_deg", r.rotation_deg[k]},
                    {"dp_c_pa", c.dp_c_pa},
                    {"bracket_pa", {c.lo_pa, c.hi_pa}},
                    {"converged", c.converged},
                    {"status", c.status},
                    {"evaluations", c.evaluations.size()}});
  }
  return {{"replicas", runs},
          {"replicas_converged", r.converged},
          {"replica_mean_pa", r.mean_pa},
          {"replica_sd_pa", r.sd_pa},
          {"dp_c_error_pa", r.error_pa}};
}

}  // namespace pcrit
