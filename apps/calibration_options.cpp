#include "apps/calibration_options.hpp"

#include <cstdio>

namespace pcrit::cli {

void add_model_options(CLI::App* sub, std::shared_ptr<calib::ModelChoice> choice, const std::vector<std::string>& models,
                       bool with_tension) {
  choice->name = models.front();
  sub->add_option("--model", choice->name, "critical-pressure model")->check(CLI::IsMember(models))->capture_default_str();
  sub->add_option("--table", choice->table_paths,
                  "surrogate table: CSV t_over_r0,w_over_r0,kappa_hat,f with provenance comments; several (repeat "
                  "--table) are one model that answers each (T, w) from the finest table holding it, never a blend "
                  "(docs/model.md); default: the built-in data/surrogate/static_d02.csv, the static threshold at its "
                  "converged settings")
      ->check(CLI::ExistingFile);
  if (with_tension) add_young_laplace_options(sub, choice);
}

nlohmann::json report_tables(const calib::ModelChoice& choice) {
  if (choice.name != "surrogate") return nlohmann::json::object();
  return report_tables(choice, calib::surrogate_tables(choice));
}

nlohmann::json report_tables(const calib::ModelChoice& choice, const std::vector<calib::SurrogateSet::Member>& tables) {
  nlohmann::json j = nlohmann::json::object();
  if (choice.name != "surrogate") return j;
  nlohmann::json names = nlohmann::json::array(), provenance = nlohmann::json::array();
  for (const auto& m : tables) {
    const auto& p = m.table.provenance;
    std::printf("table: %s — %s; %s; code %s\n", m.label.c_str(), p.at("source").c_str(), p.at("resolution").c_str(),
                p.at("code_version").c_str());
    names.push_back(m.label);
    provenance.push_back({{"table", m.label},
                          {"source", p.at("source")},
                          {"resolution", p.at("resolution")},
                          {"code_version", p.at("code_version")}});
  }
  j["table"] = names.size() == 1 ? names[0] : names;
  j["table_provenance"] = provenance.size() == 1 ? provenance[0] : provenance;
  return j;
}

void add_young_laplace_options(CLI::App* sub, std::shared_ptr<calib::ModelChoice> choice) {
  sub->add_option_function<double>(
           "--tension-n-per-m", [choice](double v) { choice->tension_n_per_m = v; },
           "Young–Laplace cortical tension T_c [N/m] (healthy ≈ 4.6e-6)")
        ->check(CLI::Range(1e-9, 1.0));
  sub->add_option_function<double>(
         "--rear-radius-um", [choice](double v) { choice->rear_radius_m = v * 1e-6; },
         "Young–Laplace rear radius R_b,rear [µm] (default R0, the unconfined rear)")
      ->check(CLI::Range(0.1, 100.0));
}

void add_range_option(CLI::App* sub, const std::string& name, std::vector<double>& um_pair, const std::string& help) {
  sub->add_option(name, um_pair, help)->expected(2)->check(CLI::Range(0.1, 100.0))->capture_default_str();
}

}  // namespace pcrit::cli
