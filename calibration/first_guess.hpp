#pragma once
// A bisection's first pressure read off a surrogate table (e.g. the quasi-static one), scaled.
// A coupled SPH sweep whose every point starts near its own ΔP_c needs fewer forward runs than
// one that starts each point at the scaling guess (solver/critical/critical_pressure.hpp).
#include <functional>
#include <string>

#include "calibration/surrogate_table.hpp"
#include "solver/scene/scene.hpp"

namespace pcrit::calib {

// scale × the table's ΔP_c [Pa] at the scene's (T, w, G_s, κ). Outside the table the nearest
// table point is used and `warn` is told (it is a first guess only: the bisection brackets from it).
std::function<double(const Scene&)> first_guess_from_table(SurrogateTable table, double scale,
                                                           std::function<void(const std::string&)> warn = {});

}  // namespace pcrit::calib
