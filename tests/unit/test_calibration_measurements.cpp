// Measured-data CSV: loading, grouping, and rejection of bad rows naming line and column.
#include <gtest/gtest.h>

#include <fstream>

#include "calibration/measurements.hpp"
#include "solver/common/errors.hpp"

using namespace pcrit;
using namespace pcrit::calib;

namespace {
const std::string kHead = "t_um,w_um,dp_c_pa,sigma_pa,group,source\n";
std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "calib_meas_" + name;
  std::ofstream(path) << text;
  return path;
}
std::string error_of(const std::string& text) {
  try {
    load_measurements(write_text("bad.csv", text));
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST(Measurements, LoadsAndGroupsInOrder) {
  const auto data = load_measurements(write_text(
      "ok.csv", "# provenance\n" + kHead + "3.0,2.4,4.56,0.3,healthy,paper\n3.2,2.0,9.1,0.4,ring,x\n3.1,2.6,3.9,0.3,healthy,\n"));
  ASSERT_EQ(data.size(), 3u);
  EXPECT_DOUBLE_EQ(data[0].t_m, 3.0e-6);
  EXPECT_DOUBLE_EQ(data[1].w_m, 2.0e-6);
  EXPECT_EQ(data[2].line, 5);
  const auto g = group_measurements(data);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0].first, "healthy");
  EXPECT_EQ(g[0].second.size(), 2u);
  EXPECT_EQ(g[1].first, "ring");
}

TEST(Measurements, ModelErrorIsAddedInQuadrature) {
  std::vector<Measurement> data(2);
  data[0].dp_c_pa = 4.0;
  data[0].sigma_pa = 0.3;
  data[1].dp_c_pa = 12.0;
  data[1].sigma_pa = 0.5;
  const auto widened = with_relative_model_error(data, 0.1);
  EXPECT_DOUBLE_EQ(widened[0].sigma_pa, 0.5);  // √(0.3² + 0.4²)
  EXPECT_DOUBLE_EQ(widened[1].sigma_pa, 1.3);  // √(0.5² + 1.2²)
  EXPECT_DOUBLE_EQ(widened[1].dp_c_pa, 12.0);
  EXPECT_DOUBLE_EQ(with_relative_model_error(data, 0.0)[0].sigma_pa, 0.3);
}

TEST(Measurements, BadRowsNameLineAndColumn) {
  EXPECT_NE(error_of(kHead + "3.0,2.4,4.56,0.3,h,s\n3.0,abc,4.56,0.3,h,s\n").find("line 3 column 'w_um'"), std::string::npos);
  EXPECT_NE(error_of(kHead + "3.0,2.4,-1,0.3,h,s\n").find("line 2 column 'dp_c_pa'"), std::string::npos);
  EXPECT_NE(error_of(kHead + "3.0,2.4,4.5,0,h,s\n").find("line 2 column 'sigma_pa'"), std::string::npos);
  EXPECT_NE(error_of(kHead + "3.0,2.4,4.5,0.3,,s\n").find("line 2 column 'group'"), std::string::npos);
  EXPECT_NE(error_of(kHead + "300,2.4,4.5,0.3,h,s\n").find("line 2 column 't_um'"), std::string::npos);
  EXPECT_NE(error_of(kHead + "3.0,2.4,nan,0.3,h,s\n").find("column 'dp_c_pa'"), std::string::npos);
  EXPECT_NE(error_of(kHead + "3.0,2.4,4.5,0.3,h\n").find("line 2"), std::string::npos);
  EXPECT_NE(error_of("t,w,dp,s,g,src\n3,2,1,1,h,s\n").find("header"), std::string::npos);
  EXPECT_NE(error_of(kHead).find("no data rows"), std::string::npos);
  EXPECT_NE(error_of(kHead + "3.0,2.4e,4.5,0.3,h,s\n").find("column 'w_um'"), std::string::npos);
}
