#pragma once
// Options the calibration subcommands share (--model, --table, --tension-n-per-m,
// --rear-radius-um), bound to one ModelChoice, so every subcommand spells them alike.
#include <CLI/CLI.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/model_factory.hpp"

namespace pcrit::cli {

// `models` lists the --model values this subcommand accepts (first = default).
void add_model_options(CLI::App* sub, std::shared_ptr<calib::ModelChoice> choice, const std::vector<std::string>& models,
                       bool with_tension);

// What a surrogate choice answers from, loaded once: prints one line per table, "table: NAME —
// SOURCE; RESOLUTION; code VERSION", and returns the JSON fields "table" (the path as a string for
// one table, as scripts read it; a list for several; the built-in default by its repository path
// and "(built in)") and "table_provenance" (each one's source, resolution and code_version). An
// empty object, and nothing printed, for another model.
nlohmann::json report_tables(const calib::ModelChoice& choice);
// The same for tables the caller has loaded already (calib::surrogate_tables(choice)).
nlohmann::json report_tables(const calib::ModelChoice& choice, const std::vector<calib::SurrogateSet::Member>& tables);

// --tension-n-per-m and --rear-radius-um only.
void add_young_laplace_options(CLI::App* sub, std::shared_ptr<calib::ModelChoice> choice);

// Reads "lo hi" ranges given in µm (two values) into SI.
void add_range_option(CLI::App* sub, const std::string& name, std::vector<double>& um_pair, const std::string& help);

}  // namespace pcrit::cli
