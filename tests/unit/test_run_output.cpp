// The files of one run (solver/run/run_output): a particle frame draws the cell where its
// membrane is, also when the cell straddles the end of the periodic funnel unit.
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

}  // namespace
}  // namespace pcrit
