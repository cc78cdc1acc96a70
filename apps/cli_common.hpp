#pragma once
// Shared pieces of the thin command line: scene options bound to the scene-field table,
// scene files (TOML) applied under the command line, JSON output.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/critical/coupled_evaluator.hpp"
#include "solver/critical/quasi_static_evaluator.hpp"
#include "solver/run/cell_run.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit::calib {
class TableFirstGuess;
}

namespace pcrit::cli {

// One subcommand: its CLI11 app and what it does once options are final.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;
};

// Adds --config FILE and every scene key (--t-um, --gs-n-per-m, …) to `sub`, bound to *scene.
void add_scene_options(CLI::App* sub, std::shared_ptr<Scene> scene);

// The command line as given ("pcrit sub --opt …"), for provenance in the files a command writes.
std::string& command_line();

// Adds --json FILE.
void add_json_option(CLI::App* sub, std::string& path);

// Applies the scene file named by the subcommand's --config (if any): each key sets the
// option of the same name unless the command line gave it. Unknown keys, sections and
// non-configurable keys are errors (InputError naming the key and the file).
void apply_config_file(CLI::App* sub);
// Every numeric option of every subcommand refuses nan and ±inf with exit 2 naming the option
// (CLI11's Range lets NaN through: every comparison with it is false). Call once all are registered.
void refuse_non_finite_numbers(CLI::App& app);

// Writes `j` to `path` (no-op for an empty path). Throws InputError if it cannot.
void write_json(const std::string& path, const nlohmann::json& j);

// Adds --wall-range-over-d (up to max_over_d) and --wall-range-max-um, bound to `w`.
void add_wall_range_options(CLI::App* sub, MembraneWallRule& w, const std::string& group, double max_over_d);

// Adds the coupled-run options (--t-max-s, guards, repulsion …) bound to `r`.
void add_run_options(CLI::App* sub, RunOptions& r);

// Options of the ΔP_c search (critical, sweep).
// --method picks the forward model behind the bisection: the coupled SPH–membrane run ("sph")
// or the membrane-only quasi-static push ("quasi-static").
struct CriticalCliOptions {
  CriticalOptions critical;
  std::string method = "sph";
  CoupledEvaluatorOptions coupled;
  QuasiStaticEvaluatorOptions quasi_static;
  double dp_guess_pa = 0;
  std::string dp_guess_table;  // surrogate table giving each scene's first pressure (× dp_guess_scale)
  double dp_guess_scale = 1.0;
  bool dp_guess_learn = false;  // sweep: the scale from the nearest finished point (TableFirstGuess::learn)
  std::shared_ptr<calib::TableFirstGuess> table_guess;  // set from dp_guess_table by finish_critical_options
  bool no_cache = false;
  bool with_run_options = true;  // the coupled run's options (and its wall rule) are on the command line
};
void add_critical_options(CLI::App* sub, CriticalCliOptions& c);
void finish_critical_options(CriticalCliOptions& c, const CLI::App& sub);  // after parsing; throws InputError
EvaluatorFactory evaluator_factory(const CriticalCliOptions& c);
// One bisection run as a progress line on stderr ("  ΔP = … Pa: blocked (…); bracket […]").
void print_evaluation(const Evaluation& e, const CriticalResult& so_far);

// Options of the quasi-static push (its loading step, seal, and with `wall_rule` the membrane–wall
// range, which otherwise comes from the run options), bound to `o`.
void add_quasi_static_options(CLI::App* sub, QuasiStaticEvaluatorOptions& o, bool wall_rule = false);

// Registered subcommands (one per apps/cmd_*.cpp).
Command register_geometry(CLI::App& app);
Command register_simulate(CLI::App& app);
Command register_critical(CLI::App& app);
Command register_sweep(CLI::App& app);
Command register_stretch(CLI::App& app);
Command register_predict(CLI::App& app);
Command register_young_laplace(CLI::App& app);
Command register_fit(CLI::App& app);
Command register_design(CLI::App& app);
Command register_isostiffness(CLI::App& app);
Command register_flow(CLI::App& app);
Command register_quasi_static(CLI::App& app);
Command register_table(CLI::App& app);

}  // namespace pcrit::cli
