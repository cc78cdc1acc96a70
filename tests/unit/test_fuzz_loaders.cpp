// The measurement and surrogate-table loaders on thousands of mutated files: each either loads or
// throws InputError; no other exception, no crash, no hang (tests/support/mutate.hpp). Inputs that
// once broke a loader live in tests/fuzz_corpus/ and are read first.
#include <gtest/gtest.h>

#include <fstream>

#include "calibration/measurements.hpp"
#include "calibration/surrogate_table.hpp"
#include "solver/common/errors.hpp"
#include "tests/support/mutate.hpp"

namespace pcrit {
namespace {

template <class Load>
void fuzz(const std::string& seed_path, const std::string& corpus_prefix, int cases, Load load) {
  const std::vector<std::string> inputs = test::fuzz_inputs(seed_path, corpus_prefix, cases, 20261);
  ASSERT_FALSE(inputs.empty()) << seed_path;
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
