#pragma once
// Force plate with six uniaxial load cells in a Stewart-like arrangement.
//
// Cell i sits at r_i (plate frame: origin at the centre of the top surface, x forward,
// y left, z up) and measures the force f_i it applies to the plate along its unit axis u_i
// (compression positive). Calibration: f_i = gain_i * (raw_i - offset_i) - tare_i.
// With the plate in static equilibrium the ground reaction wrench on the operator, about
// the plate origin, is
//   W = [F; M] = A f,   A = [u_1 ... u_6; r_1 x u_1 ... r_6 x u_6]   (6x6).
// Centre of pressure on the surface z = h_s (GRF applied at p = (c_x, c_y, h_s) plus a free
// moment T_z):  c_x = (h_s F_x - M_y) / F_z,   c_y = (M_x + h_s F_y) / F_z,
//               T_z = M_z - c_x F_y + c_y F_x.
// The plate is "occupied" when F_z rises above occupied_on_n and stays so until it falls
// below occupied_off_n (hysteresis); the CoP is valid only while occupied.
// Conditioning: A's moment rows are divided by the largest lever arm |r_i| before its
// condition number is computed, so the check does not depend on the unit of length.
// Parsed from YAML by satyrr::hmi_core_config (satyrr/hmi/hmi_config_yaml.hpp).
#include <Eigen/Dense>
#include <array>
#include <cstddef>

#include "satyrr/common/config_fields.hpp"
#include "satyrr/common/range.hpp"

namespace satyrr::hmi {

struct LoadCell {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // normalised by parse_force_plate
  double gain_n_per_v = 1.0;
  double offset_v = 0.0;
  double tare_n = 0.0;
};

struct ForcePlateConfig {
  std::array<LoadCell, 6> cells{};
  double surface_height_m = 0.0;
  double max_condition_number = 1000.0;
  double occupied_on_n = 250.0;
  double occupied_off_n = 150.0;
  double home_cop_x_m = 0.0;  // CoP of the operator standing upright (p_x source origin)
  double home_cop_y_m = 0.0;

  // Ranges, occupancy hysteresis, unit cell axes and a well-conditioned geometry; throws
  // std::invalid_argument naming the field ("force_plate.cells[3].axis") and the value.
  void validate() const;
};

// The field tables of the `force_plate:` section (satyrr/common/config_fields.hpp): each key
// once; the member initialisers are the defaults (the six cells' geometry has none that
// works: the shipped file gives it).
template <class V, fields::Of<LoadCell> C>
void visit_fields(V& v, C& c) {
  v.numbers("position_m", c.position_m, Range::closed(-2.0, 2.0),
            "r_i in the plate frame (origin: the top surface's centre, x forward, z up)");
  v.numbers("axis", c.axis, Range::closed(-1.0, 1.0),
            "u_i, the measuring axis (a unit vector, compression positive)");
  v.required("gain_n_per_v", c.gain_n_per_v, Range{0.0, 1e6, false, true},
             "calibration: f_i = gain_i * (raw_i - offset_i) - tare_i");
  v.number("offset_v", c.offset_v, Range::closed(-100.0, 100.0), "calibration offset");
  v.number("tare_n", c.tare_n, Range::closed(-1000.0, 1000.0), "calibration tare");
}

template <class V, fields::Of<ForcePlateConfig> C>
void visit_fields(V& v, C& c) {
  v.number("surface_height_m", c.surface_height_m, Range::closed(-0.2, 0.2),
           "h_s: the surface the centre of pressure lies on");
  v.number("max_condition_number", c.max_condition_number, Range{1.0, 1e9, false, true},
           "of A with moment rows divided by the largest lever arm");
  v.number("occupied_on_n", c.occupied_on_n, Range::positive(),
           "somebody on the plate above this vertical force ...");
  v.number("occupied_off_n", c.occupied_off_n, Range::positive(),
           "... until it drops below this one (then: stop)");
  v.number("home_cop_x_m", c.home_cop_x_m, Range::closed(-0.5, 0.5),
           "CoP of the operator standing upright (p_x source origin)");
  v.number("home_cop_y_m", c.home_cop_y_m, Range::closed(-0.5, 0.5),
           "CoP of the operator standing upright, lateral");
  v.list("cells", 6, {"needs exactly 6 load cells", true}, "the six load cells",
         [&c](auto& e, std::size_t i) { visit_fields(e, c.cells[i]); });
}

// The occupancy hysteresis, unit cell axes, then a well-conditioned geometry (of the axes
// normalised, as parse_force_plate leaves them).
void check_rules(const ForcePlateConfig& c, const fields::RuleCheck& r);

struct Wrench {
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_nm = Eigen::Vector3d::Zero();
};

struct ForcePlateReading {
  Wrench wrench;         // ground reaction on the operator, about the plate origin
  double cop_x_m = 0.0;  // plate frame
  double cop_y_m = 0.0;
  double free_moment_z_nm = 0.0;
  bool occupied = false;
  bool cop_valid = false;
};

using CellArray = std::array<double, 6>;

// Geometry matrix A (see above).
Eigen::Matrix<double, 6, 6> force_plate_geometry(const ForcePlateConfig& c);
// Length-normalised condition number of A (infinite when singular).
double force_plate_condition_number(const ForcePlateConfig& c);

class ForcePlate {
 public:
  // Throws std::invalid_argument when the geometry is singular or ill-conditioned.
  explicit ForcePlate(const ForcePlateConfig& config);

  // Wrench and CoP from raw cell values; updates the occupancy hysteresis.
  ForcePlateReading update(const CellArray& raw_v) noexcept;
  // Pure parts, also used by the simulation to invert the plate.
  Wrench wrench_from_cell_forces(const CellArray& force_n) const noexcept;
  CellArray cell_forces_from_raw(const CellArray& raw_v) const noexcept;
  CellArray cell_forces_for_wrench(const Wrench& w) const noexcept;  // A^-1 W
  CellArray raw_for_wrench(const Wrench& w) const noexcept;          // calibration inverted
  // The wrench of a ground reaction force applied at (cop_x, cop_y) on the surface, plus T_z.
  Wrench wrench_for_load(const Eigen::Vector3d& force_n, double cop_x_m, double cop_y_m,
                         double free_moment_z_nm) const noexcept;

  const ForcePlateConfig& config() const noexcept { return config_; }
  double condition_number() const noexcept { return condition_; }

 private:
  ForcePlateConfig config_;
  Eigen::Matrix<double, 6, 6> a_;
  Eigen::Matrix<double, 6, 6> a_inv_;
  double condition_;
  bool occupied_ = false;
};

}  // namespace satyrr::hmi
