// The assembled cell-in-funnel system before any step: phases where they belong,
// the membrane particles carrying the fluid shell they replace, the repulsion range rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/common/errors.hpp"
#include "solver/coupling/cell_in_funnel.hpp"
#include "solver/coupling/crossing_counter.hpp"
#include "solver/geometry/seeding.hpp"
#include "solver/quasistatic/quasi_static_push.hpp"

namespace pcrit {
namespace {

class SetupAtResolution : public ::testing::TestWithParam<double> {};

TEST_P(SetupAtResolution, PhasesMassAndRepulsion) {
  Scene s;
  s.d_over_r0 = GetParam();
  const auto sys = build_cell_in_funnel(s, CouplingOptions{});
  const sph::Particles& p = sys->fluid->particles();
  const double d = s.spacing_m();
  // Counts by phase agree with the bookkeeping.
  EXPECT_EQ(p.count(sph::phase_bit(sph::Phase::Plasma)), sys->plasma);
  EXPECT_EQ(p.count(sph::phase_bit(sph::Phase::Cytoplasm)), sys->cytoplasm);
  EXPECT_EQ(p.count(sph::phase_bit(sph::Phase::Membrane)), sys->x_m.size());
  EXPECT_GT(sys->cytoplasm, 0u);
  // No fluid particle starts on the wrong side of the membrane.
  EXPECT_EQ(count_crossings(sys->membrane.mesh(), sys->x_m, p, sys->funnel.length_m()), 0u);
  // Mass: plasma + cytoplasm + membrane particles hold the mass of the seeded lattice.
  const SeededParticles seeded = seed_particles(sys->funnel, d, 2.0 * sys->h_m);
  double mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.phase[i] != sph::Phase::Wall) mass += p.mass_kg[i];
  const double expected = sys->rho0_kg_per_m3 * seeded.fluid.size() * seeded.particle_volume_m3;
  EXPECT_NEAR(mass / expected, 1.0, 1e-12);
  // … and the membrane particles about that of a shell of thickness d (clearance d/2 each side).
  double shell = 0;
  for (double m : sys->mass_kg) shell += m;
  EXPECT_NEAR(shell / (sys->rho0_kg_per_m3 * sys->membrane.rest_area_m2() * d), 1.0, 0.15);
  // The cell lies flat in the chamber, inside the fluid, and the repulsion does not act at rest.
  const Vec3 c = sys->centre_m();
  EXPECT_NEAR(c.x(), sys->funnel.chamber_centre_x_m(), 1e-9);
  for (const auto& x : sys->x_m) EXPECT_LT(sys->funnel.sdf(x), 0.0);
  double closest = 1e9;
  for (const auto& x : sys->x_m) closest = std::min(closest, -sys->funnel.sdf(x));
  EXPECT_GT(closest, sys->wall.range_m);
  EXPECT_LE(sys->wall.range_m, d);
}

INSTANTIATE_TEST_SUITE_P(Resolutions, SetupAtResolution, ::testing::Values(0.3, 0.15));

TEST(CellInFunnelSetup, ACellTurnTurnsTheMeshAboutItsAxisAndNothingElse) {
  // Scene::cell_turn_deg turns each vertex about the cell's axis (z through its centre): the same
  // cell, its vertices elsewhere. Distances to the centre and heights are kept; angles move by the turn.
  Scene s;
  s.d_over_r0 = 0.3;
  const auto flat = build_cell_in_funnel(s, CouplingOptions{});
  s.cell_turn_deg = 30.0;
  const auto turned = build_cell_in_funnel(s, CouplingOptions{});
  ASSERT_EQ(flat->x_m.size(), turned->x_m.size());
  const Vec3 c = flat->centre_m();
  EXPECT_NEAR((turned->centre_m() - c).norm(), 0.0, 1e-12);
  const double turn = 30.0 * M_PI / 180.0;
  for (std::size_t i = 0; i < flat->x_m.size(); ++i) {
    const Vec3 a = flat->x_m[i] - c, b = turned->x_m[i] - c;
    EXPECT_NEAR(b.x(), std::cos(turn) * a.x() - std::sin(turn) * a.y(), 1e-12);
    EXPECT_NEAR(b.y(), std::sin(turn) * a.x() + std::cos(turn) * a.y(), 1e-12);
    EXPECT_EQ(b.z(), a.z());
  }
}

TEST(CellInFunnelSetup, RepulsionRangeIsTheSameInThinAndThickChannels) {
  // r_c narrows the channel by ≈ 2 r_c: it must not depend on T (or w), or ΔP_c's trend with
  // T would be the range's. min(d, 0.1 µm) at every T (and every d up to 2 µm); d itself where d
  // is smaller.
  Scene s;
  s.d_over_r0 = 0.3;  // d = 1.17 µm
  for (double t_um : {3.0, 5.0}) {
    s.geometry.t_m = t_um * 1e-6;
    EXPECT_DOUBLE_EQ(build_cell_in_funnel(s, CouplingOptions{})->wall.range_m, 0.1e-6) << "T = " << t_um;
  }
  EXPECT_DOUBLE_EQ(MembraneWallRule{}.range_m(0.08e-6), 0.08e-6);
  // A film asked for far below d is the film taken, not raised to a floor.
  MembraneWallRule thin;
  thin.max_range_m = 0.01e-6;
  EXPECT_DOUBLE_EQ(thin.range_m(1.17e-6), 0.01e-6);
  s.d_over_r0 = 0.15;
  CouplingOptions o;
  o.wall.max_range_m = 0.01e-6;
  EXPECT_DOUBLE_EQ(build_cell_in_funnel(s, o)->wall.range_m, 0.01e-6);
}

TEST(CellInFunnelSetup, FluidSpringsAreSizedFromTheLoadWithAGsFloor) {
  // k = max(10 ΔP, 75 G_s/R0) d for the fluid–wall spring and the barrier: the load term above
  // ΔP = 7.5 G_s/R0 (9.6 Pa for G_s = 5 µN/m, R0 = 3.9 µm), the floor below; both double when G_s
  // and ΔP do (scaling law).
  Scene s;
  s.d_over_r0 = 0.3;
  const double d = s.spacing_m();
  const double floor_pa = 75.0 * 5e-6 / 3.9e-6;  // 96.15 Pa
  ASSERT_DOUBLE_EQ(s.membrane.gs_n_per_m, 5e-6);
  ASSERT_DOUBLE_EQ(s.membrane.shape.r0_m, 3.9e-6);
  const CouplingOptions o;
  auto sys = build_cell_in_funnel(s, o);
  for (double dp : {40.0, 9.0, 2.0}) {
    set_driving_pressure(*sys, s.membrane, o, dp);
    const double expected = std::max(10.0 * dp, floor_pa) * d;
    EXPECT_NEAR(sys->fluid_wall.stiffness_n_per_m, expected, 1e-12 * expected) << dp << " Pa";
    EXPECT_NEAR(sys->barrier.stiffness_n_per_m, expected, 1e-12 * expected) << dp << " Pa";
  }
  const double k_low = sys->fluid_wall.stiffness_n_per_m;  // at 2 Pa: the floor
  MembraneParams stiff = s.membrane;
  stiff.gs_n_per_m *= 2;
  set_driving_pressure(*sys, stiff, o, 4.0);
  EXPECT_NEAR(sys->fluid_wall.stiffness_n_per_m, 2 * k_low, 1e-12 * k_low);
  CouplingOptions none = o;
  none.fluid_spring_floor_over_gs_r0 = 0;
  set_driving_pressure(*sys, s.membrane, none, 2.0);
  EXPECT_NEAR(sys->barrier.stiffness_n_per_m, 20.0 * d, 1e-12);
}

TEST(CellInFunnelSetup, OffsetCellStartsOffTheMidlineInsideTheFluid) {
  // A lateral offset moves the whole cell (and its cytoplasm) by that much; one that would put it
  // within a spacing of the side wall is an input error naming the field (pcrit exits 2).
  Scene s;
  s.d_over_r0 = 0.3;
  CouplingOptions o;
  const double y0 = build_cell_in_funnel(s, o)->centre_m().y();
  o.cell_offset_y_m = 0.5e-6;
  const auto sys = build_cell_in_funnel(s, o);
  EXPECT_NEAR(sys->centre_m().y() - y0, 0.5e-6, 1e-12);
  EXPECT_EQ(count_crossings(sys->membrane.mesh(), sys->x_m, sys->fluid->particles(), sys->funnel.length_m()), 0u);
  double closest = 1e9;
  for (const auto& x : sys->x_m) closest = std::min(closest, -sys->funnel.sdf(x));
  EXPECT_GT(closest, sys->wall.range_m);  // no wall force at rest
  o.cell_offset_y_m = -3e-6;
  try {
    build_cell_in_funnel(s, o);
    ADD_FAILURE() << "no error for a 3 µm offset";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cell_offset_y_um"), std::string::npos) << e.what();
  }
}

TEST(CellInFunnelSetup, AStartFurtherDownTheChamberMovesTheCellAndItsCytoplasm) {
  // The cell's centre at x = 9 µm instead of the chamber's centre (6 µm): the same cell and cytoplasm,
  // moved 3 µm, no wall force at rest. Past the last x whose cell is one spacing clear of the walls
  // (the taper's shoulder at 12 µm), or with its rear upstream of x = 0, an input error names the field.
  Scene s;
  s.d_over_r0 = 0.3;
  CouplingOptions o;
  const auto at_centre = build_cell_in_funnel(s, o);
  o.cell_start_x_m = 9e-6;
  const auto sys = build_cell_in_funnel(s, o);
  EXPECT_NEAR(sys->centre_m().x() - at_centre->centre_m().x(), 3e-6, 1e-12);
  EXPECT_NEAR(sys->centre_m().x(), 9e-6, 1e-12);
  // The lattice points inside differ (3 µm is not a whole number of spacings): 24 against 26 at the centre.
  EXPECT_NEAR(sys->cytoplasm_volume_ratio, at_centre->cytoplasm_volume_ratio, 0.1 * at_centre->cytoplasm_volume_ratio);
  EXPECT_EQ(count_crossings(sys->membrane.mesh(), sys->x_m, sys->fluid->particles(), sys->funnel.length_m()), 0u);
  double closest = 1e9;
  for (const auto& x : sys->x_m) closest = std::min(closest, -sys->funnel.sdf(x));
  EXPECT_GT(closest, sys->wall.range_m);
  for (double x_um : {9.5, 3.0, 30.0}) {
    o.cell_start_x_m = x_um * 1e-6;
    try {
      build_cell_in_funnel(s, o);
      ADD_FAILURE() << "no error for a start at " << x_um << " µm";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("cell_start_x_um"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("3.85 to 9.04 µm"), std::string::npos) << e.what();
    }
  }
}

TEST(CellInFunnelSetup, ShiftMovesTheCellAndItsCytoplasmOnly) {
  // The rest-state probe (RunOptions::block_probe_m) moves the membrane and the cytoplasm by the
  // same vector, the SPH copies of the vertices with them; plasma and walls stay; nothing crosses.
  Scene s;
  s.d_over_r0 = 0.3;
  const auto sys = build_cell_in_funnel(s, CouplingOptions{});
  const sph::Particles& p = sys->fluid->particles();
  const std::vector<double> x0 = p.x, y0 = p.y, z0 = p.z;
  const Vec3 c0 = sys->centre_m();
  const Vec3 delta(0.0, -0.05e-6, 0.0);
  shift_cell(*sys, delta);
  EXPECT_NEAR((sys->centre_m() - c0 - delta).norm(), 0.0, 1e-15);
  std::size_t moved = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool cell = p.phase[i] == sph::Phase::Membrane || p.phase[i] == sph::Phase::Cytoplasm;
    EXPECT_EQ(p.x[i], x0[i]);
    EXPECT_EQ(p.z[i], z0[i]);
    EXPECT_DOUBLE_EQ(p.y[i], cell ? y0[i] + delta.y() : y0[i]) << "particle " << i;
    moved += cell;
  }
  EXPECT_EQ(moved, sys->cytoplasm + sys->x_m.size());
  for (std::size_t v = 0; v < sys->x_m.size(); ++v)
    EXPECT_EQ(p.y[p.index_of_id[sys->vertex_id[v]]], sys->x_m[v].y());
  EXPECT_EQ(count_crossings(sys->membrane.mesh(), sys->x_m, p, sys->funnel.length_m()), 0u);
}

// The cytoplasm held to the enclosed volume: at the start its SPH volume is the recorded ratio of the
// enclosed one; a drifted density is pulled back by the fraction asked (in the logarithm), by one
// factor for every cytoplasm particle, and no other particle, no mass and no membrane vertex moves.
TEST(CellInFunnelSetup, TheCytoplasmIsHeldToTheVolumeTheMembraneEncloses) {
  Scene s;
  s.d_over_r0 = 0.3;
  const auto sys = build_cell_in_funnel(s, CouplingOptions{});
  sph::Particles& p = sys->fluid->particles();
  const auto cytoplasm_volume = [&] {
    double v = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.phase[i] == sph::Phase::Cytoplasm) v += p.mass_kg[i] / p.rho_kg_per_m3[i];
    return v;
  };
  const double enclosed = sys->membrane.volume_m3(sys->x_m);
  ASSERT_GT(sys->cytoplasm_volume_ratio, 0.0);
  EXPECT_NEAR(cytoplasm_volume() / (sys->cytoplasm_volume_ratio * enclosed), 1.0, 1e-12);
  // Drift: every cytoplasm particle 3.6 % denser, one of them 1 % more (the spread must survive).
  std::size_t first = p.size();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p.phase[i] == sph::Phase::Cytoplasm) {
      p.rho_kg_per_m3[i] *= 1.036;
      if (first == p.size()) first = i, p.rho_kg_per_m3[i] *= 1.01;
    }
  const std::vector<double> before = p.rho_kg_per_m3, mass = p.mass_kg;
  const Vec3List x = sys->x_m;
  const double gap = std::log(cytoplasm_volume() / (sys->cytoplasm_volume_ratio * enclosed));
  hold_cytoplasm_to_enclosed_volume(*sys, 0.25);
  EXPECT_NEAR(std::log(cytoplasm_volume() / (sys->cytoplasm_volume_ratio * enclosed)), 0.75 * gap, 1e-12);
  const double factor = p.rho_kg_per_m3[first] / before[first];
  EXPECT_LT(factor, 1.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(p.mass_kg[i], mass[i]);
    if (p.phase[i] == sph::Phase::Cytoplasm)
      EXPECT_NEAR(p.rho_kg_per_m3[i] / before[i], factor, 1e-14);
    else
      EXPECT_EQ(p.rho_kg_per_m3[i], before[i]);
  }
  EXPECT_EQ(sys->x_m, x);
  hold_cytoplasm_to_enclosed_volume(*sys, 1.0);
  EXPECT_NEAR(cytoplasm_volume() / (sys->cytoplasm_volume_ratio * enclosed), 1.0, 1e-12);
}

// A given start shape (the static push's cell at the taper's walls): the membrane starts there, the
// fluid is seeded around it with none on the wrong side and as much cytoplasm as the relaxed start
// holds (the same enclosed volume to 1 %); a shape of another mesh is refused.
TEST(CellInFunnelSetup, AStartShapeInTheFunnelIsSeededAroundLikeTheRelaxedOne) {
  Scene s;
  s.d_over_r0 = 0.3;
  const auto relaxed = build_cell_in_funnel(s, CouplingOptions{});
  const QuasiStaticPush push(s, QuasiStaticOptions{});
  CouplingOptions o;
  o.start_x_m = push.start_m();
  const auto sys = build_cell_in_funnel(s, o);
  EXPECT_EQ(sys->x_m, o.start_x_m);
  const sph::Particles& p = sys->fluid->particles();
  EXPECT_EQ(count_crossings(sys->membrane.mesh(), sys->x_m, p, sys->funnel.length_m()), 0u);
  EXPECT_NEAR(sys->membrane.volume_m3(sys->x_m) / relaxed->membrane.volume_m3(relaxed->x_m), 1.0, 0.01);
  // 26 and 26 lattice points at d = 0.3 R0; another lattice cut may differ by a point or two.
  EXPECT_NEAR(static_cast<double>(sys->cytoplasm) / static_cast<double>(relaxed->cytoplasm), 1.0, 0.1);
  EXPECT_EQ(sys->x_m.size(), relaxed->x_m.size());
  o.start_x_m.pop_back();
  EXPECT_THROW(build_cell_in_funnel(s, o), InputError);
}

}  // namespace
}  // namespace pcrit
