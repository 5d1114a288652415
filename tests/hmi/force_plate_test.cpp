#include "satyrr/hmi/force_plate.hpp"

#include <gtest/gtest.h>

#include <random>

#include "satyrr/hmi/hmi_config_yaml.hpp"

using namespace satyrr::hmi;
using satyrr::config::ConfigError;
using satyrr::config::ConfigSection;

namespace {

ForcePlateConfig shipped() {
  auto top = ConfigSection::load_file(SATYRR_SOURCE_DIR "/deploy/config/hmi_devices.yaml");
  return parse_force_plate(top.section("force_plate"));
}

}  // namespace

TEST(ForcePlate, point_load_at_known_place_gives_cop_within_1_mm) {
  ForcePlate plate(shipped());
  for (double x : {-0.15, 0.0, 0.07, 0.2}) {
    for (double y : {-0.1, 0.0, 0.12}) {
      const Wrench w = plate.wrench_for_load({0.0, 0.0, 736.0}, x, y, 0.0);
      const auto raw = plate.raw_for_wrench(w);
      const auto r = plate.update(raw);
      ASSERT_TRUE(r.occupied && r.cop_valid);
      EXPECT_NEAR(r.cop_x_m, x, 1e-3);
      EXPECT_NEAR(r.cop_y_m, y, 1e-3);
      EXPECT_NEAR(r.wrench.force_n.z(), 736.0, 1e-6);
    }
  }
}

TEST(ForcePlate, a_load_with_shear_and_free_moment_is_resolved) {
  ForcePlate plate(shipped());
  const Wrench w = plate.wrench_for_load({30.0, -12.0, 700.0}, 0.05, -0.03, 4.0);
  const auto r = plate.update(plate.raw_for_wrench(w));
  EXPECT_NEAR(r.cop_x_m, 0.05, 1e-9);
  EXPECT_NEAR(r.cop_y_m, -0.03, 1e-9);
  EXPECT_NEAR(r.free_moment_z_nm, 4.0, 1e-9);
}

TEST(ForcePlate, pure_moment_gives_no_force_and_no_cop_and_shifts_the_cop_of_a_weight) {
  ForcePlate plate(shipped());
  Wrench moment;
  moment.moment_nm = {0.0, -20.0, 0.0};
  const auto r = plate.update(plate.raw_for_wrench(moment));
  EXPECT_NEAR(r.wrench.force_n.norm(), 0.0, 1e-9);
  EXPECT_NEAR(r.wrench.moment_nm.y(), -20.0, 1e-9);
  EXPECT_FALSE(r.occupied) << "a pure moment is nobody standing on the plate";
  EXPECT_FALSE(r.cop_valid);
  // Weight at the centre plus M_y = -20 N m: c_x = -M_y / F_z = 20 / 800 m.
  Wrench both = plate.wrench_for_load({0.0, 0.0, 800.0}, 0.0, 0.0, 0.0);
  both.moment_nm.y() += -20.0;
  const auto r2 = plate.update(plate.raw_for_wrench(both));
  EXPECT_NEAR(r2.cop_x_m, 20.0 / 800.0, 1e-9);
}

TEST(ForcePlate, noisy_cells_give_the_cop_scatter_the_linearised_equations_predict) {
  ForcePlate plate(shipped());
  const double sigma_v = 0.002, fz = 736.0;
  const auto raw0 = plate.raw_for_wrench(plate.wrench_for_load({0.0, 0.0, fz}, 0.05, 0.0, 0.0));
  // Prediction: c_x = -M_y / F_z, so var(c_x) ~= var(M_y)/F_z^2 + c_x^2 var(F_z)/F_z^2 - 2 c_x
  // cov/F_z^2 with cov(W) = A G^2 A^T sigma^2 (G = diag(gain)).
  const auto a = force_plate_geometry(plate.config());
  Eigen::Matrix<double, 6, 6> g = Eigen::Matrix<double, 6, 6>::Zero();
  for (int i = 0; i < 6; ++i)
    g(i, i) = plate.config().cells[static_cast<std::size_t>(i)].gain_n_per_v;
  const Eigen::Matrix<double, 6, 6> cov = a * g * g * a.transpose() * sigma_v * sigma_v;
  const double cx = 0.05;
  const double predicted =
      std::sqrt((cov(4, 4) + cx * cx * cov(2, 2) + 2.0 * cx * cov(2, 4)) / (fz * fz));
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, sigma_v);
  double sum = 0.0, sum2 = 0.0;
  const int kN = 20000;
  for (int k = 0; k < kN; ++k) {
    auto raw = raw0;
    for (auto& v : raw) v += n(rng);
    const double c = plate.update(raw).cop_x_m;
    sum += c;
    sum2 += c * c;
  }
  const double mean = sum / kN, sd = std::sqrt(sum2 / kN - mean * mean);
  EXPECT_NEAR(mean, cx, 3.0 * predicted / std::sqrt(kN) + 1e-5) << "noise must not bias the CoP";
  EXPECT_NEAR(sd, predicted, 0.05 * predicted)
      << "CoP scatter " << sd << " vs predicted " << predicted;
}

TEST(ForcePlate, occupancy_has_hysteresis) {
  ForcePlate plate(shipped());
  auto load = [&](double fz) {
    return plate.update(plate.raw_for_wrench(plate.wrench_for_load({0, 0, fz}, 0, 0, 0)));
  };
  EXPECT_FALSE(load(200.0).occupied);
  EXPECT_TRUE(load(300.0).occupied);
  EXPECT_TRUE(load(200.0).occupied);
  EXPECT_FALSE(load(100.0).occupied);
}

TEST(ForcePlate, when_all_cells_vertical_expect_singular_geometry_refused_with_key) {
  std::string yaml = "force_plate:\n  cells:\n";
  for (int i = 0; i < 6; ++i)
    yaml += "    - {position_m: [" + std::to_string(0.2 * std::cos(i)) + ", " +
            std::to_string(0.2 * std::sin(i)) + ", 0.0], axis: [0, 0, 1], gain_n_per_v: 200}\n";
  auto top = ConfigSection::load_string(yaml, "plate.yaml");
  try {
    parse_force_plate(top.section("force_plate"));
    FAIL() << "a plate of six vertical cells cannot measure shear or M_z; it must be refused";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "force_plate.cells");
    EXPECT_EQ(e.line(), 2);
    EXPECT_NE(std::string(e.what()).find("ill-conditioned"), std::string::npos) << e.what();
  }
  ForcePlateConfig c = shipped();
  for (auto& cell : c.cells) cell.axis = Eigen::Vector3d::UnitZ();
  EXPECT_THROW(ForcePlate{c}, std::invalid_argument);
}
