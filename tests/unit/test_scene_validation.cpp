// Scene validation in the library (what the CLI relies on): ranges and cross-field rules.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "solver/common/errors.hpp"
#include "solver/membrane/evans_fung.hpp"
#include "solver/scene/scene_fields.hpp"

namespace pcrit {
namespace {

TEST(EvansFung, PaperShapeNumbers) {
  const EvansFungShape s;
  EXPECT_NEAR(s.max_thickness_m() / 1e-6, 2.566, 0.005);    // Eq. (7): 2.57 µm
  EXPECT_NEAR(s.volume_m3() / 1e-18, 93.6, 0.1);            // Eq. (7): 93.6 µm³ (paper ≈ 92)
  EXPECT_NEAR(s.area_m2() / 1e-12, 133.5, 0.2);             // Eq. (7): 133.5 µm² (paper ≈ 132)
}

TEST(SceneValidation, DefaultSceneIsValid) { EXPECT_NO_THROW(validate_scene(Scene{})); }

TEST(SceneValidation, KeysAreUniqueAndDefaultsInRange) {
  std::set<std::string> keys;
  Scene s;
  for (const auto& f : numeric_fields()) {
    EXPECT_TRUE(keys.insert(f.key).second) << f.key;
    const double v = f.ref(s) / f.to_si;
    EXPECT_GE(v, f.lo) << f.key;
    EXPECT_LE(v, f.hi) << f.key;
  }
  for (const auto& f : choice_fields()) EXPECT_TRUE(keys.insert(f.key).second) << f.key;
}

void expect_input_error(const Scene& s, const std::string& key) {
  try {
    validate_scene(s);
    FAIL() << "expected InputError naming " << key;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("allowed range"), std::string::npos) << e.what();
  }
}

TEST(SceneValidation, TooThinForTheCell) {
  Scene s;
  s.geometry.t_m = 2.5e-6;
  expect_input_error(s, "--t-um");
}

TEST(SceneValidation, NegativeShoulder) {
  Scene s;
  s.geometry.taper_angle_deg = 30.0;  // 2·12·tan30° = 13.9 µm > 9.6 µm
  expect_input_error(s, "--chamber-extra-um");
}

TEST(SceneValidation, OutOfRangeAndNonFinite) {
  Scene s;
  s.membrane.gs_n_per_m = -1.0;
  expect_input_error(s, "--gs-n-per-m");
  Scene n;
  n.dp_pa = std::nan("");
  expect_input_error(n, "--dp-pa");
}

}  // namespace
}  // namespace pcrit
