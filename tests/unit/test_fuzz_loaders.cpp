// The measurement and surrogate-table loaders on thousands of mutated files: each either loads or
// throws InputError; no other exception, no crash, no hang (tests/support/mutate.hpp). Inputs that
// once broke a loader live in tests/fuzz_corpus/ and are read first.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "calibration/measurements.hpp"
#include "calibration/surrogate_table.hpp"
#include "solver/common/errors.hpp"
#include "tests/support/mutate.hpp"

namespace pcrit {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class Load>
void fuzz(const std::string& seed_path, const std::string& corpus_prefix, int cases, Load load) {
  const std::string seed = read_file(std::string(PCRIT_SOURCE_DIR) + "/" + seed_path);
  ASSERT_FALSE(seed.empty()) << seed_path;
  std::vector<std::string> inputs;
  for (const auto& e : std::filesystem::directory_iterator(std::string(PCRIT_SOURCE_DIR) + "/tests/fuzz_corpus"))
    if (e.path().filename().string().rfind(corpus_prefix, 0) == 0) inputs.push_back(read_file(e.path().string()));
  std::mt19937 rng(20261);
  for (int k = 0; k < cases; ++k) inputs.push_back(test::mutate(seed, rng));
  const std::string path = ::testing::TempDir() + "fuzz_" + corpus_prefix + ".csv";
  int loaded = 0, refused = 0;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    std::ofstream(path, std::ios::binary) << inputs[k];
    try {
      load(path);
      ++loaded;
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      FAIL() << "case " << k << ": " << typeid(e).name() << ": " << e.what() << "\n--- input ---\n" << inputs[k];
    }
  }
  EXPECT_GT(refused, 0);  // the mutations do reach the loader's checks
  EXPECT_GT(loaded + refused, cases - 1);
}

TEST(FuzzLoaders, MeasurementCsvLoadsOrIsBadInput) {
  fuzz("data/measured/synthetic_example.csv", "measurements", 3000,
       [](const std::string& p) { calib::load_measurements(p); });
}

TEST(FuzzLoaders, SurrogateTableLoadsOrIsBadInput) {
  fuzz("data/surrogate/standin_synthetic.csv", "table", 1500,
       [](const std::string& p) { calib::load_surrogate_table(p); });
}

}  // namespace
}  // namespace pcrit
