#include "apps/cli_common.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "solver/common/errors.hpp"
#include "solver/common/format.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit::cli {

std::string& command_line() {
  static std::string line;
  return line;
}

void add_scene_options(CLI::App* sub, std::shared_ptr<Scene> scene) {
  sub->add_option("--config", "scene file (TOML, keys as the long options without '--'; the command line wins)")
      ->check(CLI::ExistingFile)
      ->configurable(false);
  for (const auto& f : numeric_fields()) {
    const double current = f.ref(*scene) / f.to_si;
    auto* opt = sub->add_option_function<double>(
                       "--" + f.key, [scene, &f](double v) { f.ref(*scene) = v * f.to_si; }, f.help)
                    ->default_str(short_number(current))
                    ->check(CLI::Range(f.lo, f.hi))
                    ->group("Scene");
    (void)opt;
  }
  for (const auto& f : choice_fields()) {
    sub->add_option_function<std::string>(
           "--" + f.key, [scene, &f](const std::string& v) { f.set(*scene, v); }, f.help)
        ->default_str(f.get(*scene))
        ->check(CLI::IsMember(f.allowed))
        ->group("Scene");
  }
}

void add_json_option(CLI::App* sub, std::string& path) {
  sub->add_option("--json", path, "write the result as JSON to this file (keys carry SI units)");
}

void refuse_non_finite_numbers(CLI::App& app) {
  const CLI::Validator finite(
      [](std::string& v) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(v.c_str(), &end);
        if (end != v.c_str() && *end == '\0' && !std::isfinite(x)) return "must be a finite number, not '" + v + "'";
        return {};
      },
      "");
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
    for (CLI::Option* opt : sub->get_options()) {
      const std::string type = opt->get_type_name();
      if (type.rfind("FLOAT", 0) == 0 || type.rfind("INT", 0) == 0) opt->check(finite);
    }
}

void apply_config_file(CLI::App* sub) {
  auto* cfg = sub->get_option_no_throw("--config");
  if (cfg == nullptr || cfg->count() == 0) return;
  const std::string path = cfg->as<std::string>();
  std::vector<CLI::ConfigItem> items;
  try {
    items = CLI::ConfigTOML().from_file(path);
  } catch (const CLI::ParseError& e) {
    throw InputError("--config '" + path + "': " + e.what());
  }
  for (const auto& item : items) {
    if (item.name == "++" || item.name == "--") continue;  // section markers
    const std::string key = item.fullname();
    CLI::Option* opt = item.parents.empty() ? sub->get_option_no_throw("--" + item.name) : nullptr;
    if (opt == nullptr || !opt->get_configurable() || opt == cfg)
      throw InputError("--config '" + path + "': unknown key '" + key + "' (keys are the long options of '" +
                       sub->get_name() + "' without '--'; see --help)");
    if (opt->count() > 0) continue;  // the command line wins
    try {
      opt->add_result(item.inputs);
      opt->run_callback();
    } catch (const CLI::ParseError& e) {
      throw InputError("--config '" + path + "': key '" + key + "': " + e.what());
    }
  }
}

void write_json(const std::string& path, const nlohmann::json& j) {
  if (path.empty()) return;
  std::ofstream out(path);
  if (!out) throw InputError("--json: cannot write file '" + path + "'");
  out << j.dump(2) << '\n';
}

}  // namespace pcrit::cli
