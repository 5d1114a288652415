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
  fields::validate_fields(*this, FieldCheck("force_plate"));
}

void check_rules(const ForcePlateConfig& c, const fields::RuleCheck& r) {
  r.require(c.occupied_off_n < c.occupied_on_n, "occupied_off_n", "must be below occupied_on_n");
  ForcePlateConfig unit = c;
  for (std::size_t i = 0; i < c.cells.size(); ++i) {
    const Eigen::Vector3d& axis = c.cells[i].axis;
    r.require(std::fabs(axis.norm() - 1.0) <= 0.01, "cells[" + std::to_string(i) + "].axis",
              "must be a unit vector (norm within 1 %)");
    unit.cells[i].axis = axis.normalized();
  }
  const double cond = force_plate_condition_number(unit);
  if (!(cond <= c.max_condition_number)) {
    std::ostringstream o;
    o << "load-cell geometry is singular or ill-conditioned (condition number " << cond << " > "
      << c.max_condition_number << "): the six cells cannot resolve the wrench";
    r.require(false, "cells", o.str());
  }
}

}  // namespace satyrr::hmi
