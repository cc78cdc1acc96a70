#pragma once
// Sweep grids over scene keys, e.g. "t_um=3.0,3.6 w_um=1.8:3.0:0.3":
// space-separated axes; each axis is key=list (comma-separated values) or key=start:stop:step
// (inclusive of stop within half a step). Keys are scene keys, '_' and '-' alike.
#include <string>
#include <utility>
#include <vector>

#include "solver/scene/scene.hpp"

namespace pcrit {

struct GridAxis {
  std::string key;  // canonical scene key, e.g. "t-um"
  std::vector<double> values;
};

// Throws InputError naming the offending axis.
std::vector<GridAxis> parse_grid(const std::string& spec);

// All combinations (first axis slowest), each as a scene derived from `base` and the list
// of (key, value) that made it.
struct GridPoint {
  Scene scene;
  std::vector<std::pair<std::string, double>> coordinates;
};
std::vector<GridPoint> expand_grid(const Scene& base, const std::vector<GridAxis>& axes);

}  // namespace pcrit
