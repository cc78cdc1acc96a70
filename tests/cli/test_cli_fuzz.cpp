// Mutated scene files, measurement CSVs and surrogate tables through the command line: every run
// exits 0 or 2 (with "pcrit: error:" and a message), within 20 s; never a crash, an abort or a hang.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "tests/cli/cli_runner.hpp"
#include "tests/support/mutate.hpp"

namespace pcrit::test {
namespace {

// `args` holds FILE where the mutated file goes.
void fuzz_cli(const std::string& seed_path, const std::string& prefix, const std::string& args, int cases) {
  const std::vector<std::string> inputs = fuzz_inputs(seed_path, prefix, cases, 7);
  ASSERT_FALSE(inputs.empty()) << seed_path;
  const std::string file = ::testing::TempDir() + "cli_fuzz_" + prefix + (prefix == "scene" ? ".toml" : ".csv");
  std::string command = args;
  command.replace(command.find("FILE"), 4, file);
  int refused = 0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    std::ofstream(file, std::ios::binary) << inputs[k];
    // timeout: a hang is a failure (exit 124), as is a signal (128 + n).
    const CliResult r = run_pcrit_with("timeout -k 2 20 ", command);
    if (r.exit_code == 2) {
      ++refused;
      ASSERT_NE(r.output.find("pcrit: error: "), std::string::npos) << "case " << k << ":\n" << r.output;
    } else {
      ASSERT_EQ(r.exit_code, 0) << "case " << k << ":\n" << r.output << "\n--- input ---\n" << inputs[k];
    }
  }
  EXPECT_GT(refused, 0);
}

TEST(CliFuzz, MutatedSceneFilesRunOrAreBadInput) {
  fuzz_cli("data/scenes/wu2015.toml", "scene", "predict --model young-laplace --tension-n-per-m 4.6e-6 --config FILE",
           150);
}

TEST(CliFuzz, MutatedMeasurementFilesFitOrAreBadInput) {
  fuzz_cli("data/measured/synthetic_example.csv", "measurements", "young-laplace --data FILE", 150);
}

TEST(CliFuzz, MutatedTablesPredictOrAreBadInput) {
  fuzz_cli("data/surrogate/standin_synthetic.csv", "table",
           "predict --model surrogate --table FILE --t-um 3 --w-um 2.4 --gs-n-per-m 5e-6 --kappa-j 2e-19", 150);
}

// Every numeric option of every subcommand, as read off its --help, given a non-finite value: exit 2
// naming the option, before any work starts (a value let through would start the job and time out).
TEST(CliFuzz, EveryNumericOptionRefusesNonFiniteValues) {
  const std::vector<std::string> subcommands = {"geometry", "stretch",  "flow",  "simulate",     "critical",
                                                "sweep",    "predict",  "young-laplace", "fit", "design",
                                                "isostiffness", "quasi-static"};  // `table` has no numeric option
  const std::regex numeric(R"(^\s+(--[a-z0-9-]+) (FLOAT|INT))");
  int tried = 0;
  for (const auto& sub : subcommands) {
    const CliResult help = run_pcrit(sub + " --help");
    ASSERT_EQ(help.exit_code, 0) << sub;
    std::set<std::string> options;
    std::istringstream lines(help.output);
    for (std::string line; std::getline(lines, line);) {
      std::smatch m;
      if (std::regex_search(line, m, numeric)) options.insert(m[1]);
    }
    EXPECT_FALSE(options.empty()) << sub;
    for (const auto& option : options)
      for (const char* value : {"nan", "inf", "-inf"}) {
        const CliResult r = run_pcrit_with("timeout -k 2 10 ", sub + " " + option + " " + value);
        EXPECT_EQ(r.exit_code, 2) << sub << " " << option << " " << value << ":\n" << r.output;
        EXPECT_NE(r.output.find(option), std::string::npos) << sub << " " << option << " " << value << ":\n" << r.output;
        ++tried;
      }
  }
  EXPECT_GT(tried, 300);
}

}  // namespace
}  // namespace pcrit::test
