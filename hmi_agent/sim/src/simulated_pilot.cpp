#include "satyrr/hmi_sim/simulated_pilot.hpp"

#include <cmath>
#include <numbers>

namespace satyrr::hmi_sim {
namespace {
constexpr double kG = 9.81;
}

SimulatedPilot::SimulatedPilot(const satyrr::hmi::HmiConfig& config, const PilotBodyParams& body,
                               PilotScript script, unsigned seed)
    : config_(config),
      body_(body),
      script_(std::move(script)),
      plate_(config.plate),
      kin_(config.torso),
      rng_(seed),
      reflex_(body.reflex, config.pilot.spring.stiffness_px_npm,
              config.pilot.spring.damping_px_nspm) {}

void SimulatedPilot::set_state(const Eigen::Vector2d& q, const Eigen::Vector2d& qdot) noexcept {
  q_ = q;
  qdot_ = qdot;
  r_f_ = q;
}

Eigen::Vector2d SimulatedPilot::device_tau() const noexcept {
  return kin_.jacobian(q_).transpose() * force_;
}

double SimulatedPilot::kinetic_energy_j() const noexcept {
  return 0.5 * body_.torso_mass_kg * qdot_(0) * qdot_(0) +
         0.5 * body_.twist_inertia_kgm2 * qdot_(1) * qdot_(1);
}

void SimulatedPilot::advance(double dt_s) noexcept {
  const int n = body_.substeps > 0 ? body_.substeps : 1;
  const double h = dt_s / n;
  const double height = config_.pilot.pivot_height_m;
  const Eigen::Vector2d mass(body_.torso_mass_kg, body_.twist_inertia_kgm2);
  const Eigen::Vector2d w(2.0 * std::numbers::pi * body_.lean_bandwidth_hz,
                          2.0 * std::numbers::pi * body_.twist_bandwidth_hz);
  const double lean_m =
      body_.active
          ? reflex_.step(device_tau()(0), q_(0) - config_.pilot.spring.rest_px_m, qdot_(0), dt_s)
          : 0.0;
  for (int k = 0; k < n; ++k) {
    const PilotTarget tgt = has_override_ ? override_ : script_.target_at(t_s_);
    on_plate_ = tgt.on_plate;
    const Eigen::Vector2d tau = device_tau();
    Eigen::Vector2d u = Eigen::Vector2d::Zero();
    Eigen::Vector2d topple = Eigen::Vector2d::Zero();
    if (body_.active) {
      const Eigen::Vector2d r(tgt.p_x_m + lean_m, tgt.gamma_rad);
      r_f_ += (r - r_f_) * (h / (body_.reaction_lag_s + h));
      felt_ += (tau - felt_) * (h / (body_.force_adapt_s + h));
      topple(0) = mass(0) * kG / height * q_(0);
      u = mass.cwiseProduct(w.cwiseProduct(w).cwiseProduct(r_f_ - q_) -
                            2.0 * w.cwiseProduct(qdot_)) -
          felt_;
      u(0) -= topple(0);
    }
    qddot_ = (topple + u + tau).cwiseQuotient(mass);
    qdot_ += qddot_ * h;
    q_ += qdot_ * h;
    t_s_ += h;
  }
}

satyrr::hmi::HmiRawSample SimulatedPilot::raw_sample(std::int64_t stamp_mono_ns,
                                                     std::int64_t stamp_realtime_ns) noexcept {
  satyrr::hmi::HmiRawSample s;
  const Eigen::Vector2d tau = device_tau();
  satyrr::hmi::Wrench w;
  if (on_plate_) {
    const double h = config_.pilot.pivot_height_m;
    const double m = body_.mass_kg, mt = body_.torso_mass_kg;
    const double fx = mt * qddot_(0) - tau(0);
    const double cop_x =
        body_.ankle_x_m + q_(0) - (h / kG) * (mt / m) * qddot_(0) + h * tau(0) / (m * kG);
    const double tz = body_.twist_inertia_kgm2 * qddot_(1) - tau(1);
    w = plate_.wrench_for_load({fx, 0.0, m * kG}, cop_x, 0.0, tz);
  }
  s.load_cell_v = plate_.raw_for_wrench(w);
  if (body_.cell_noise_v > 0.0) {
    std::normal_distribution<double> noise(0.0, body_.cell_noise_v);
    for (auto& v : s.load_cell_v) v += noise(rng_);
  }
  const Eigen::Vector2d l = kin_.lengths(q_);
  s.actuator_length_m = {l(0), l(1)};
  s.sample_stamp_mono_ns = stamp_mono_ns;
  s.sample_stamp_realtime_ns = stamp_realtime_ns;
  s.valid = true;
  return s;
}

}  // namespace satyrr::hmi_sim
