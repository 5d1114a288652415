#include "satyrr/hmi/force_plate.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "satyrr/common/field_check.hpp"

namespace satyrr::hmi {

Eigen::Matrix<double, 6, 6> force_plate_geometry(const ForcePlateConfig& c) {
  Eigen::Matrix<double, 6, 6> a;
  for (int i = 0; i < 6; ++i) {
    const auto& cell = c.cells[static_cast<std::size_t>(i)];
    a.block<3, 1>(0, i) = cell.axis;
    a.block<3, 1>(3, i) = cell.position_m.cross(cell.axis);
  }
  return a;
}

double force_plate_condition_number(const ForcePlateConfig& c) {
  Eigen::Matrix<double, 6, 6> a = force_plate_geometry(c);
  double lever = 0.0;
  for (const auto& cell : c.cells) lever = std::max(lever, cell.position_m.norm());
  if (lever > 0.0) a.bottomRows<3>() /= lever;
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(a);
  const auto& sv = svd.singularValues();
  if (!(sv(5) > 1e-12 * sv(0))) return std::numeric_limits<double>::infinity();
  return sv(0) / sv(5);
}

ForcePlate::ForcePlate(const ForcePlateConfig& config)
    : config_(config),
      a_(force_plate_geometry(config)),
      condition_(force_plate_condition_number(config)) {
  if (!(condition_ <= config_.max_condition_number)) {
    std::ostringstream o;
    o << "force plate geometry is ill-conditioned: condition number " << condition_ << " > "
      << config_.max_condition_number;
    throw std::invalid_argument(o.str());
  }
  a_inv_ = a_.inverse();
}

CellArray ForcePlate::cell_forces_from_raw(const CellArray& raw_v) const noexcept {
  CellArray f{};
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& c = config_.cells[i];
    f[i] = c.gain_n_per_v * (raw_v[i] - c.offset_v) - c.tare_n;
  }
  return f;
}

Wrench ForcePlate::wrench_from_cell_forces(const CellArray& force_n) const noexcept {
  const Eigen::Matrix<double, 6, 1> w =
      a_ * Eigen::Map<const Eigen::Matrix<double, 6, 1>>(force_n.data());
  return {w.head<3>(), w.tail<3>()};
}

ForcePlateReading ForcePlate::update(const CellArray& raw_v) noexcept {
  ForcePlateReading r;
  r.wrench = wrench_from_cell_forces(cell_forces_from_raw(raw_v));
  const double fz = r.wrench.force_n.z();
  if (!std::isfinite(fz)) {
    occupied_ = false;
    return r;
  }
  if (occupied_ ? fz < config_.occupied_off_n : fz > config_.occupied_on_n) occupied_ = !occupied_;
  r.occupied = occupied_;
  if (occupied_) {
    const auto& f = r.wrench.force_n;
    const auto& m = r.wrench.moment_nm;
    const double h = config_.surface_height_m;
    r.cop_x_m = (h * f.x() - m.y()) / fz;
    r.cop_y_m = (m.x() + h * f.y()) / fz;
    r.free_moment_z_nm = m.z() - r.cop_x_m * f.y() + r.cop_y_m * f.x();
    r.cop_valid = true;
  }
  return r;
}

CellArray ForcePlate::cell_forces_for_wrench(const Wrench& w) const noexcept {
  Eigen::Matrix<double, 6, 1> wv;
  wv << w.force_n, w.moment_nm;
  CellArray f{};
  Eigen::Map<Eigen::Matrix<double, 6, 1>>(f.data()) = a_inv_ * wv;
  return f;
}

CellArray ForcePlate::raw_for_wrench(const Wrench& w) const noexcept {
  CellArray raw = cell_forces_for_wrench(w);
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& c = config_.cells[i];
    raw[i] = (raw[i] + c.tare_n) / c.gain_n_per_v + c.offset_v;
  }
  return raw;
}

Wrench ForcePlate::wrench_for_load(const Eigen::Vector3d& force_n, double cop_x_m, double cop_y_m,
                                   double free_moment_z_nm) const noexcept {
  const Eigen::Vector3d p(cop_x_m, cop_y_m, config_.surface_height_m);
  return {force_n, p.cross(force_n) + Eigen::Vector3d(0.0, 0.0, free_moment_z_nm)};
}

void ForcePlateConfig::validate() const {
  const FieldCheck f("force_plate");
  f.range("surface_height_m", surface_height_m, Range::closed(-0.2, 0.2));
  f.range("max_condition_number", max_condition_number, Range{1.0, 1e9, false, true});
  f.range("occupied_on_n", occupied_on_n, Range::positive());
  f.range("occupied_off_n", occupied_off_n, Range::positive());
  f.require(occupied_off_n < occupied_on_n, "occupied_off_n", "must be below occupied_on_n");
  f.range("home_cop_x_m", home_cop_x_m, Range::closed(-0.5, 0.5));
  f.range("home_cop_y_m", home_cop_y_m, Range::closed(-0.5, 0.5));
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const FieldCheck c = f.at("cells[" + std::to_string(i) + "]");
    const LoadCell& cell = cells[i];
    for (int k = 0; k < 3; ++k) {
      c.range("position_m[" + std::to_string(k) + "]", cell.position_m(k),
              Range::closed(-2.0, 2.0));
      c.range("axis[" + std::to_string(k) + "]", cell.axis(k), Range::closed(-1.0, 1.0));
    }
    c.require(std::fabs(cell.axis.norm() - 1.0) <= 0.01, "axis",
              "must be a unit vector (norm within 1 %)");
    c.range("gain_n_per_v", cell.gain_n_per_v, Range{0.0, 1e6, false, true});
    c.range("offset_v", cell.offset_v, Range::closed(-100.0, 100.0));
    c.range("tare_n", cell.tare_n, Range::closed(-1000.0, 1000.0));
  }
  const double cond = force_plate_condition_number(*this);
  if (!(cond <= max_condition_number)) {
    std::ostringstream o;
    o << "load-cell geometry is singular or ill-conditioned (condition number " << cond << " > "
      << max_condition_number << "): the six cells cannot resolve the wrench";
    f.fail("cells", o.str());
  }
}

}  // namespace satyrr::hmi
