// pcrit: critical pressure of a red blood cell in a funnel constriction.
// Thin front end: parse options, apply the scene file, call the library, print.
#include <iostream>
#include <vector>

#include "apps/cli_common.hpp"
#include "solver/common/errors.hpp"
#include "solver/common/interrupt.hpp"
#include "pcrit_version.hpp"

int main(int argc, char** argv) {
  using namespace pcrit;
  CLI::App app{
      "pcrit — critical pressure drop ΔP_c that pushes a red blood cell through a funnel constriction of "
      "thickness T and width w (SPH fluid + particle–spring membrane, Wu et al. 2015), and the calibration and "
      "design tools around it. Units: lengths in µm on the command line (keys end in -um), everything else SI; "
      "JSON output is SI with the unit in each key."};
  app.set_version_flag("--version", std::string(kProjectVersion) + " (" + kCodeVersion + ")");
  app.require_subcommand(1);
  std::vector<cli::Command> commands = {
      cli::register_geometry(app), cli::register_stretch(app),  cli::register_flow(app),
      cli::register_simulate(app), cli::register_critical(app), cli::register_sweep(app),
      cli::register_predict(app),  cli::register_young_laplace(app), cli::register_fit(app),
      cli::register_design(app),   cli::register_isostiffness(app), cli::register_quasi_static(app),
      cli::register_table(app)};
  cli::refuse_non_finite_numbers(app);

  for (int k = 0; k < argc; ++k) {
    const std::string a = k ? argv[k] : "pcrit";
    const bool quote = a.find_first_of(" \t\"'") != std::string::npos;
    cli::command_line() += (k ? " " : "") + (quote ? "\"" + a + "\"" : a);
  }
  install_interrupt_handlers();
  try {
    app.parse(argc, argv);
    for (auto& c : commands) {
      if (!c.app->parsed()) continue;
      cli::apply_config_file(c.app);
      return c.run();
    }
    return kExitBadInput;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    std::cerr << "pcrit: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const InputError& e) {
    std::cerr << "pcrit: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const NumericalError& e) {
    std::cerr << "pcrit: " << e.what() << "\n";
    return kExitNumerical;
  } catch (const Interrupted&) {
    std::cerr << "pcrit: interrupted; everything finished so far is stored\n";
    return 130;
  }
}
