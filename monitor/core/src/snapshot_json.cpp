#include "satyrr/monitor/snapshot_json.hpp"

#include <cinttypes>
#include <cmath>
#include <cstdio>

namespace satyrr::monitor {
namespace {

// Builds one JSON object; fields are appended in call order.
class Obj {
 public:
  explicit Obj(std::string& out) : out_(out) { out_ += '{'; }
  ~Obj() { out_ += '}'; }
  Obj(const Obj&) = delete;
  Obj& operator=(const Obj&) = delete;

  std::string& key(const char* k) {
    if (!first_) out_ += ',';
    first_ = false;
    out_ += '"';
    out_ += k;
    out_ += "\":";
    return out_;
  }
  void num(const char* k, double v) { append_number(key(k), v); }
  void uint(const char* k, std::uint64_t v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%" PRIu64, v);
    key(k) += buf;
  }
  // 64-bit ids as hex strings: a JavaScript number holds only 53 bits exactly.
  void id(const char* k, std::uint64_t v) {
    char buf[24];
    std::snprintf(buf, sizeof buf, "\"%016" PRIx64 "\"", v);
    key(k) += buf;
  }
  void boolean(const char* k, bool v) { key(k) += v ? "true" : "false"; }
  void str(const char* k, const std::string& v) { key(k) += json_string(v); }
  void pair(const char* k, const double (&v)[2]) {
    std::string& o = key(k);
    o += '[';
    append_number(o, v[0]);
    o += ',';
    append_number(o, v[1]);
    o += ']';
  }

  static void append_number(std::string& o, double v) {
    if (!std::isfinite(v)) {
      o += "null";
      return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    o += buf;
  }

 private:
  std::string& out_;
  bool first_ = true;
};

void stream(Obj& parent, const StreamAge& a) {
  Obj o(parent.key("stream"));
  o.boolean("received", a.received);
  o.uint("samples", a.samples);
  o.num("age_s", a.age_s);
}

void latency(std::string& out, const LatencyView& l) {
  Obj o(out);
  o.boolean("valid", l.valid);
  o.num("p50_ms", l.p50_ms);
  o.num("p99_ms", l.p99_ms);
  o.num("max_ms", l.max_ms);
}

void robot(std::string& out, const RobotView& r) {
  Obj o(out);
  stream(o, r.stream);
  o.id("session_id", r.session_id);
  o.uint("seq", r.seq);
  o.str("safety_state", r.safety_state);
  o.str("safety_reason", r.safety_reason);
  o.boolean("motors_damped", r.motors_damped);
  o.id("controller_session_id", r.controller_session_id);
  o.boolean("balance_valid", r.balance_valid);
  o.num("pitch_rad", r.pitch_rad);
  o.num("pitch_rate_radps", r.pitch_rate_radps);
  o.num("position_m", r.position_m);
  o.num("velocity_mps", r.velocity_mps);
  o.num("velocity_des_mps", r.velocity_des_mps);
  o.num("yaw_rad", r.yaw_rad);
  o.num("yaw_rate_radps", r.yaw_rate_radps);
  o.num("height_m", r.height_m);
  o.pair("wheel_torque_nm", r.wheel_torque_nm);
  o.pair("hip_torque_nm", r.hip_torque_nm);
  o.uint("device_fault_flags", r.device_fault_flags);
  std::string& f = o.key("device_faults");
  f += '[';
  for (std::size_t i = 0; i < r.device_faults.size(); ++i) {
    if (i > 0) f += ',';
    f += json_string(r.device_faults[i]);
  }
  f += ']';
  o.uint("loop_overruns", r.loop_overruns);
  o.uint("cmd_received_count", r.cmd_received_count);
}

void command(std::string& out, const CommandView& c) {
  Obj o(out);
  stream(o, c.stream);
  o.id("session_id", c.session_id);
  o.uint("seq", c.seq);
  o.str("mode", c.mode);
  o.str("source", c.source);
  o.num("forward_velocity_mps", c.forward_velocity_mps);
  o.num("yaw_rate_radps", c.yaw_rate_radps);
  o.num("tilt_des_rad", c.tilt_des_rad);
  o.boolean("arm_request", c.arm_request);
}

void hmi(std::string& out, const HmiView& h) {
  Obj o(out);
  stream(o, h.stream);
  o.num("p_x_input_m", h.p_x_input_m);
  o.num("torso_px_m", h.torso_px_m);
  o.num("torso_gamma_rad", h.torso_gamma_rad);
  o.num("theta_h_rad", h.theta_h_rad);
  o.pair("actuator_force_n", h.actuator_force_n);
  o.boolean("nobody_on_plate", h.nobody_on_plate);
  o.str("stop_reason", h.stop_reason);
  o.boolean("link_up", h.link_up);
  o.boolean("estop", h.estop);
}

void link(std::string& out, const LinkView& l) {
  Obj o(out);
  stream(o, l.stream);
  o.uint("received", l.received);
  o.uint("lost", l.lost);
  o.num("loss_percent_window", l.loss_percent_window);
  o.num("loss_percent_total", l.loss_percent_total);
  o.uint("max_loss_run", l.max_loss_run);
  latency(o.key("one_way"), l.one_way);
  latency(o.key("age_at_use"), l.age_at_use);
  latency(o.key("rtt"), l.rtt);
  o.str("one_way_method", l.one_way_method);
  o.uint("deadline_missed", l.deadline_missed);
  o.uint("liveliness_lost", l.liveliness_lost);
}

}  // namespace

std::string json_string(const std::string& text) {
  std::string o;
  o.reserve(text.size() + 2);
  o += '"';
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"':
        o += "\\\"";
        break;
      case '\\':
        o += "\\\\";
        break;
      case '\n':
        o += "\\n";
        break;
      case '\r':
        o += "\\r";
        break;
      case '\t':
        o += "\\t";
        break;
      default:
        if (c < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          o += buf;
        } else {
          o += ch;
        }
    }
  }
  o += '"';
  return o;
}

std::string to_json(const MonitorSnapshot& s) {
  std::string out;
  out.reserve(2048);
  {
    Obj o(out);
    o.num("t_s", s.t_s);
    robot(o.key("robot"), s.robot);
    command(o.key("command"), s.command);
    hmi(o.key("hmi"), s.hmi);
    link(o.key("link_command"), s.link_command);
    link(o.key("link_state"), s.link_state);
    o.boolean("secure", s.secure);
    o.uint("unauthenticated_participants", s.unauthenticated_participants);
    o.uint("undecodable_samples", s.undecodable_samples);
  }
  return out;
}

}  // namespace satyrr::monitor
