// A .vtp written by write_vtp reads back to its points (9 significant digits); a file that is not
// one is refused, naming the file. The static push takes such a shape as its start.
#include <gtest/gtest.h>

#include <fstream>

#include "solver/common/errors.hpp"
#include "solver/io/vtk_reader.hpp"
#include "solver/io/vtk_writer.hpp"
#include "solver/quasistatic/quasi_static_push.hpp"

namespace pcrit {
namespace {

TEST(VtkReader, PointsWrittenReadBack) {
  const std::string path = ::testing::TempDir() + "points.vtp";
  VtpData d;
  d.points_m = {Vec3(1.5e-6, -2.25e-6, 3.125e-7), Vec3(2.4e-5, 0, -1e-6), Vec3(1.0 / 3.0 * 1e-6, 7e-6, 0)};
  d.triangles = {{0, 1, 2}};
  d.scalars = {{"s", {1, 2, 3}}};
  write_vtp(path, d);
  const Vec3List x = read_vtp_points_m(path);
  ASSERT_EQ(x.size(), d.points_m.size());
  for (std::size_t i = 0; i < x.size(); ++i) EXPECT_LE((x[i] - d.points_m[i]).norm(), 1e-9 * 2.4e-5) << i;
}

TEST(VtkReader, WhatIsNotAPointListIsRefusedNamingTheFile) {
  const std::string dir = ::testing::TempDir();
  const auto refused = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + name) << text;
    try {
      read_vtp_points_m(dir + name);
    } catch (const InputError& e) {
      return std::string(e.what()).find(name) != std::string::npos;
    }
    return false;
  };
  EXPECT_TRUE(refused("none.vtp", "<VTKFile></VTKFile>"));
  EXPECT_TRUE(refused("binary.vtp", "<Points>\n<DataArray format=\"binary\">AAAA</DataArray></Points>"));
  EXPECT_TRUE(refused("nan.vtp", "<Points>\n<DataArray format=\"ascii\">1 2 3\n4 x 6</DataArray></Points>"));
  EXPECT_TRUE(refused("empty.vtp", "<Points>\n<DataArray format=\"ascii\"></DataArray></Points>"));
  EXPECT_THROW(read_vtp_points_m(dir + "missing.vtp"), InputError);
}

TEST(QuasiStaticPushStart, AGivenShapeIsTheLoadingPathsStartAndAnotherMeshsIsRefused) {
  Scene s;
  s.d_over_r0 = 0.3;
  const QuasiStaticPush usual(s, QuasiStaticOptions{});
  QuasiStaticOptions o;
  o.start_x_m = usual.start_m();
  for (auto& q : o.start_x_m) q.x() += 0.5e-6;
  const QuasiStaticPush given(s, o);
  EXPECT_EQ(given.start_m(), o.start_x_m);
  o.start_x_m.pop_back();
  EXPECT_THROW(QuasiStaticPush(s, o), InputError);
}

}  // namespace
}  // namespace pcrit
