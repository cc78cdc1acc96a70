#pragma once
// PNG plots through gnuplot: write the script next to the PNG and run it.
#include <string>

namespace pcrit::calib {

// Runs `script` (gnuplot commands; the caller sets the output) with gnuplot. Returns false
// (and writes nothing else) when gnuplot is missing or fails; the script is kept as
// png_path + ".gp" so the figure can be remade.
bool run_gnuplot(const std::string& png_path, const std::string& script);

}  // namespace pcrit::calib
