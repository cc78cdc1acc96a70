#pragma once
// SQLite store of forward-run evaluations and critical pressures.
// Evaluations are keyed by a hash of everything that can change a run's outcome (the
// scene without ΔP, the run options, the code version) plus ΔP, the t_max factor and the
// run's density scale, so no simulation is run twice; each row is committed on its own, so an
// interrupted bisection or sweep loses nothing that finished.
#include <optional>
#include <string>
#include <vector>

#include "solver/critical/bisection.hpp"

struct sqlite3;

namespace pcrit {

struct StoredCritical {
  double dp_c_pa, lo_pa, hi_pa;
  bool converged;
  std::string status;
  int evaluations;
  double wall_s;
};

// One finished point as stored: the bisection's inputs and what its evaluation key stands for
// (scene without ΔP, run options, code version), both as the JSON they were stored as.
struct StoredCriticalRow {
  std::string bisection_json, evaluation_json;  // evaluation_json empty if the key was never described
  StoredCritical result;
  std::string created_utc;
};

class ResultStore {
 public:
  explicit ResultStore(const std::string& path);  // throws InputError if it cannot open
  ~ResultStore();
  ResultStore(const ResultStore&) = delete;
  ResultStore& operator=(const ResultStore&) = delete;

  // Remembers what a key stands for (the canonical inputs as JSON), for audits.
  void describe_key(const std::string& key, const std::string& inputs_json);

  // Every stored evaluation of a key (each `cached`), in the order they were stored.
  std::vector<Evaluation> evaluations(const std::string& key) const;
  void store_evaluation(const std::string& key, const Evaluation& ev);

  std::optional<StoredCritical> find_critical(const std::string& key) const;
  void store_critical(const std::string& key, const std::string& inputs_json, const CriticalResult& r, double wall_s);

  int count_evaluations(const std::string& key) const;

  // Every finished point, oldest first (for a table built from a whole database).
  std::vector<StoredCriticalRow> critical_rows() const;

 private:
  void exec(const std::string& sql) const;
  void add_scale_columns();
  sqlite3* db_ = nullptr;
  bool scaled_evaluations_ = false;  // the evaluations table has density_scale, reynolds and mach
  std::string path_;
};

}  // namespace pcrit
