#include "calibration/measurements.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "calibration/csv_reader.hpp"
#include "solver/common/errors.hpp"

namespace pcrit::calib {

namespace {
const std::vector<std::string> kHeader = {"t_um", "w_um", "dp_c_pa", "sigma_pa", "group", "source"};
}

std::vector<Measurement> load_measurements(const std::string& path) {
  const CsvFile f = read_csv(path, kHeader);
  std::vector<Measurement> out;
  for (const auto& row : f.rows) {
    Measurement m;
    m.line = row.line;
    const double t_um = csv_number(f, row, 0);
    const double w_um = csv_number(f, row, 1);
    m.dp_c_pa = csv_number(f, row, 2);
    m.sigma_pa = csv_number(f, row, 3);
    if (!(t_um >= 0.5 && t_um <= 50.0)) csv_fail(f, row.line, "t_um", "must be in [0.5, 50] µm");
    if (!(w_um >= 0.5 && w_um <= 30.0)) csv_fail(f, row.line, "w_um", "must be in [0.5, 30] µm");
    if (!(m.dp_c_pa > 0.0 && m.dp_c_pa <= 1e4)) csv_fail(f, row.line, "dp_c_pa", "must be in (0, 1e4] Pa");
    if (!(m.sigma_pa > 0.0 && m.sigma_pa <= 1e4)) csv_fail(f, row.line, "sigma_pa", "must be in (0, 1e4] Pa");
    m.group = row.fields[4];
    m.source = row.fields[5];
    if (m.group.empty()) csv_fail(f, row.line, "group", "empty, expected a group name (e.g. healthy)");
    m.t_m = t_um * 1e-6;
    m.w_m = w_um * 1e-6;
    out.push_back(m);
  }
  return out;
}

std::vector<std::pair<std::string, std::vector<Measurement>>> group_measurements(
    const std::vector<Measurement>& data) {
  std::vector<std::pair<std::string, std::vector<Measurement>>> groups;
  for (const auto& m : data) {
    auto it = groups.begin();
    while (it != groups.end() && it->first != m.group) ++it;
    if (it == groups.end()) {
      groups.push_back({m.group, {}});
      it = groups.end() - 1;
    }
    it->second.push_back(m);
  }
  return groups;
}

std::vector<Measurement> with_relative_model_error(std::vector<Measurement> data, double cv) {
  for (auto& m : data) m.sigma_pa = std::hypot(m.sigma_pa, cv * m.dp_c_pa);
  return data;
}

void write_measurements(const std::string& path, const std::vector<Measurement>& data,
                        const std::vector<std::string>& comments) {
  std::ofstream out(path);
  if (!out) throw InputError("cannot write '" + path + "'");
  for (const auto& c : comments) out << "# " << c << "\n";
  out << "t_um,w_um,dp_c_pa,sigma_pa,group,source\n";
  char buf[256];
  for (const auto& m : data) {
    std::snprintf(buf, sizeof buf, "%.4f,%.4f,%.5g,%.4g,", m.t_m * 1e6, m.w_m * 1e6, m.dp_c_pa, m.sigma_pa);
    out << buf << m.group << "," << m.source << "\n";
  }
}

}  // namespace pcrit::calib
