// The files of one run (solver/run/run_output): a particle frame draws the cell where its
// membrane is, also when the cell straddles the end of the periodic funnel unit; each fluid
// particle on the wrong side of the membrane at a sample is one row of crossings.csv.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "solver/coupling/cell_in_funnel.hpp"
#include "solver/run/run_output.hpp"

namespace pcrit {
namespace {

// The numbers of the DataArray whose opening tag holds `marker` (its start included) in an ASCII .vtp.
std::vector<double> data_array_after(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  const auto begin = text.find('>', at + marker.size()) + 1;
  std::istringstream in(text.substr(begin, text.find("</DataArray>", begin) - begin));
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

TEST(RunOutput, ACellAcrossThePeriodsEndIsWrittenInOnePieceWhereItsMembraneIs) {
  Scene s;
  s.d_over_r0 = 0.3;
  auto sys = build_cell_in_funnel(s, CouplingOptions{});
  const double period = sys->funnel.length_m();
  // Move the cell (membrane vertices unwrapped, its particles wrapped as the fluid stores them)
  // so that its centre sits on the period's end.
  const double shift = period - sys->centre_m().x();
  for (auto& x : sys->x_m) x.x() += shift;
  sph::Particles& p = sys->fluid->particles();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.phase[i] == sph::Phase::Cytoplasm || p.phase[i] == sph::Phase::Membrane)
      p.x[i] = std::fmod(p.x[i] + shift, period);
  double lo = 1e9, hi = -1e9;
  for (const auto& x : sys->x_m) lo = std::min(lo, x.x()), hi = std::max(hi, x.x());
  ASSERT_LT(lo, period);
  ASSERT_GT(hi, period);  // the membrane reaches past the period's end

  const std::string dir = testing::TempDir() + "run_output_wrap";
  RunOutputWriter writer(dir, 1);
  writer.on_sample(TrajectorySample{}, *sys, 0);
  std::ifstream in(dir + "/particles_0.vtp");
  std::stringstream text;
  text << in.rdbuf();
  const std::vector<double> phase = data_array_after(text.str(), "Name=\"phase");
  const std::vector<double> xyz = data_array_after(text.str(), "<Points>\n<DataArray");
  ASSERT_EQ(xyz.size(), 3 * phase.size());
  const double d = s.spacing_m();
  std::size_t cell = 0, plasma = 0;
  for (std::size_t n = 0; n < phase.size(); ++n) {
    const double x = xyz[3 * n];
    if (phase[n] == 0) {  // plasma: the periodic unit, as stored
      EXPECT_GE(x, 0.0);
      EXPECT_LT(x, period);
      ++plasma;
    } else {  // cytoplasm and membrane particles: within the membrane's extent, not a period away
      EXPECT_GT(x, lo - d) << n;
      EXPECT_LT(x, hi + d) << n;
      ++cell;
    }
  }
  EXPECT_EQ(cell, sys->cytoplasm + sys->x_m.size());
  EXPECT_EQ(plasma, sys->plasma);
}

TEST(RunOutput, EachCrossingIsARowOfCrossingsCsvAndItsCountGoesToTheTrajectory) {
  Scene s;
  s.d_over_r0 = 0.3;
  auto sys = build_cell_in_funnel(s, CouplingOptions{});
  const std::string dir = testing::TempDir() + "run_output_crossings";
  {
    RunOutputWriter writer(dir, 0);
    TrajectorySample a, b;
    a.t_s = 0.25;
    b.t_s = 0.5;
    b.crossings = {{7, sph::Phase::Plasma, Vec3(23.5e-6, -1.25e-6, 0.5e-6), 0.04e-6, 0.08e-6},
                   {9, sph::Phase::Cytoplasm, Vec3(25e-6, 0.0, 0.0), 1.5e-6, 1.2e-6}};
    writer.on_sample(a, *sys, 10);
    writer.on_sample(b, *sys, 20);
    RunSummary sum;
    writer.on_finish(sum, *sys);
  }
  std::ifstream in(dir + "/crossings.csv");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "t_s,particle_id,phase,x_um,y_um,z_um,depth_um,wall_gap_um");
  EXPECT_EQ(lines[1], "0.5,7,plasma,23.5,-1.25,0.5,0.04,0.08");
  EXPECT_EQ(lines[2], "0.5,9,cytoplasm,25,0,0,1.5,1.2");
  std::ifstream traj(dir + "/trajectory.csv");
  std::vector<std::string> rows;
  for (std::string line; std::getline(traj, line);) rows.push_back(line);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].substr(rows[1].rfind(',') + 1), "0");
  EXPECT_EQ(rows[2].substr(rows[2].rfind(',') + 1), "2");
}

}  // namespace
}  // namespace pcrit
