#pragma once
// The sweep the store-fault and MPI tests run: 8 points of the static threshold at d = 0.3 R0
// (deterministic on one thread, about a second a point).
#include <cstddef>
#include <string>

#include "tests/cli/cli_runner.hpp"

namespace pcrit::test {

inline const std::string kGrid = "\"t_um=3.0,3.6 w_um=2.1:3.0:0.3\"";  // 8 points
constexpr std::size_t kPoints = 8;

inline std::string sweep_args(const std::string& db) {
  return "sweep --config " + source_path("data/scenes/wu2015.toml") +
         " --method quasi-static --equilibrium-solver lbfgs --d-over-r0 0.3 --dp-step-pa 2 --tol 0.01 --grid " + kGrid +
         " --db " + db;
}

}  // namespace pcrit::test
