#pragma once
// Measured critical pressures: CSV `t_um,w_um,dp_c_pa,sigma_pa,group,source`, validated
// on load (a bad row is an InputError naming the line and the column -> exit 2).
#include <map>
#include <string>
#include <vector>

namespace pcrit::calib {

struct Measurement {
  double t_m = 0.0, w_m = 0.0;  // channel thickness and narrowest width
  double dp_c_pa = 0.0;         // measured ΔP_c
  double sigma_pa = 0.0;        // its standard deviation (weights the fits)
  std::string group;            // population, e.g. "healthy", "ring"
  std::string source;           // where the number comes from
  int line = 0;                 // line in the file, for messages
};

std::vector<Measurement> load_measurements(const std::string& path);

// Groups in order of first appearance.
std::vector<std::pair<std::string, std::vector<Measurement>>> group_measurements(
    const std::vector<Measurement>& data);

// Each σ_i replaced by √(σ_i² + (cv · ΔP_i)²): a relative model error added in quadrature, so that
// fitted intervals include the model's own uncertainty (for the coupled SPH table, the threshold
// band: docs/model.md, "ΔP_c from coupled runs"). cv = 0 returns the data unchanged.
std::vector<Measurement> with_relative_model_error(std::vector<Measurement> data, double cv);

// Writes the same format (used by tests and to produce synthetic examples).
void write_measurements(const std::string& path, const std::vector<Measurement>& data,
                        const std::vector<std::string>& comments);

}  // namespace pcrit::calib
