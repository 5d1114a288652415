#include "satyrr/testing/dds_observer.hpp"

#include <satyrr_msgs/ForceFeedbackPubSubTypes.h>
#include <satyrr_msgs/HmiStatePubSubTypes.h>
#include <satyrr_msgs/LinkStatsPubSubTypes.h>
#include <satyrr_msgs/OperatorControlPubSubTypes.h>
#include <satyrr_msgs/RobotStatePubSubTypes.h>
#include <satyrr_msgs/TeleopCommandPubSubTypes.h>

#include <atomic>
#include <chrono>
#include <ctime>
#include <satyrr_msgs/wire.hpp>
#include <stdexcept>
#include <thread>

#include "satyrr/dds/participant.hpp"
#include "satyrr/dds/sample_listener.hpp"
#include "satyrr/topics/topic_table.hpp"

namespace satyrr::testing {
namespace fdds = eprosima::fastdds::dds;
namespace msg = satyrr::wire;

struct DdsObserver::Impl {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  mutable std::mutex mutex;
  std::vector<RobotStateRecord> robot;
  std::vector<HmiStateRecord> hmi;
  std::vector<CommandRecord> commands;
  std::atomic<bool> record_commands{true};
  std::unique_ptr<dds::SampleListener<msg::TeleopCommand>> command_listener;
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<dds::SampleListener<msg::RobotState>> robot_listener;
  std::unique_ptr<dds::SampleListener<msg::HmiState>> hmi_listener;
  fdds::DataWriter* command_writer = nullptr;
  fdds::DataReader* state_reader = nullptr;
  fdds::DataReader* command_reader = nullptr;
  fdds::DataWriter* ff_writer = nullptr;
  fdds::DataWriter* operator_writer = nullptr;
  fdds::DataWriter* link_stats_writer = nullptr;
  msg::ForceFeedback ff;
  std::uint32_t ff_seq = 0;
  msg::OperatorControl checkin;
  std::uint32_t checkin_seq = 0;
  bool checking_in = true;
  double last_checkin_s = -1.0;

  dds::Participant* participant_ptr = nullptr;
  bool secure = false;
  fdds::DataWriter* lazy_writer(fdds::DataWriter*& w, fdds::Topic* t, const char* profile) {
    if (w != nullptr) return w;
    try {
      w = participant_ptr->writer(t, profile);
    } catch (const std::runtime_error&) {
      if (!secure) throw;
    }
    return w;
  }
  double now_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
};

DdsObserver::DdsObserver(int domain_id, const std::string& profiles_file)
    : DdsObserver(domain_id, profiles_file, dds::SecurityConfig{}) {}

DdsObserver::DdsObserver(int domain_id, const std::string& profiles_file,
                         const std::string& robot_name, int participant_id)
    : DdsObserver(domain_id, profiles_file, dds::SecurityConfig{}, participant_id, robot_name) {}

DdsObserver::DdsObserver(int domain_id, const std::string& profiles_file,
                         const dds::SecurityConfig& security, int participant_id,
                         const std::string& robot_name)
    : impl_(std::make_unique<Impl>()) {
  dds::DdsConfig cfg;
  cfg.robot_name = robot_name;
  cfg.profiles_file = profiles_file;
  cfg.participant_profile = "satyrr_loopback";
  cfg.domain_id = domain_id;
  cfg.security = security;
  impl_->participant =
      std::make_unique<dds::Participant>(cfg, "satyrr_test_observer", participant_id);
  auto& p = *impl_->participant;
  auto* state_topic = p.topic(p.name_of(satyrr::topics::kRobotState),
                              fdds::TypeSupport(new msg::RobotStatePubSubType()));
  auto* hmi_topic = p.topic(p.name_of(satyrr::topics::kHmiState),
                            fdds::TypeSupport(new msg::HmiStatePubSubType()));
  auto* cmd_topic = p.topic(p.name_of(satyrr::topics::kTeleopCommand),
                            fdds::TypeSupport(new msg::TeleopCommandPubSubType()));
  auto* ff_topic = p.topic(p.name_of(satyrr::topics::kForceFeedback),
                           fdds::TypeSupport(new msg::ForceFeedbackPubSubType()));
  Impl* impl = impl_.get();
  impl_->robot_listener = std::make_unique<dds::SampleListener<msg::RobotState>>(
      [impl](const dds::Received<msg::RobotState>& rx) {
        const msg::RobotState& m = rx.sample;
        RobotStateRecord r;
        r.t_s = impl->now_s();
        r.session_id = m.header().session_id();
        r.state = static_cast<std::uint32_t>(m.safety_state());
        r.reason = m.safety_reason();
        r.balance_valid = m.balance_valid();
        r.pitch_rad = m.pitch_rad();
        r.velocity_mps = m.velocity_mps();
        r.position_m = m.position_m();
        r.motors_damped = m.motors_damped();
        r.controller_session_id = m.controller_session_id();
        r.rejected_foreign_commands = m.rejected_foreign_commands();
        r.device_fault_flags = m.device_fault_flags();
        r.echo_session_id = m.echo().session_id();
        r.echo_seq = m.echo().seq();
        r.yaw_rad = m.yaw_rad();
        r.loop_overruns = m.loop_overruns();
        r.rejected_foreign_writer = m.rejected_foreign_writer();
        r.rejected_implausible_seq = m.rejected_implausible_seq();
        r.rejected_operator_control = m.rejected_operator_control();
        r.rejected_link_stats = m.rejected_link_stats();
        std::lock_guard<std::mutex> lock(impl->mutex);
        impl->robot.push_back(r);
      });
  impl_->hmi_listener = std::make_unique<dds::SampleListener<msg::HmiState>>(
      [impl](const dds::Received<msg::HmiState>& rx) {
        const msg::HmiState& m = rx.sample;
        HmiStateRecord r;
        r.t_s = impl->now_s();
        r.session_id = m.header().session_id();
        r.link_up = m.link_up();
        r.estop = m.estop();
        r.actuator_force_n[0] = m.actuator_force_n()[0];
        r.actuator_force_n[1] = m.actuator_force_n()[1];
        r.feedback_ramp = m.feedback_ramp();
        r.p_x_input_m = m.p_x_input_m();
        r.theta_h_rad = m.theta_h_rad();
        r.stop_reason = static_cast<std::uint32_t>(m.stop_reason());
        std::lock_guard<std::mutex> lock(impl->mutex);
        impl->hmi.push_back(r);
      });
  impl_->command_listener = std::make_unique<dds::SampleListener<msg::TeleopCommand>>(
      [impl](const dds::Received<msg::TeleopCommand>& rx) {
        if (!impl->record_commands.load(std::memory_order_relaxed)) return;
        const msg::TeleopCommand& m = rx.sample;
        CommandRecord r;
        r.t_s = impl->now_s();
        r.session_id = m.header().session_id();
        r.seq = m.header().seq();
        r.mode = static_cast<std::uint32_t>(m.mode());
        r.forward_velocity_mps = m.forward_velocity_mps();
        r.yaw_rate_radps = m.yaw_rate_radps();
        r.tilt_des_rad = m.tilt_des_rad();
        r.arm_request = m.arm_request();
        std::lock_guard<std::mutex> lock(impl->mutex);
        impl->commands.push_back(r);
      });
  // Under DDS Security, Access-Permissions refuses an endpoint the identity may not have:
  // it is not created (Participant::writer / reader throw).
  const auto writer_or_refused = [&](fdds::Topic* t, const char* profile) -> fdds::DataWriter* {
    if (!security.enabled) return p.writer(t, profile);
    try {
      return p.writer(t, profile);
    } catch (const std::runtime_error&) {
      return nullptr;
    }
  };
  const auto reader_or_refused = [&](fdds::Topic* t, const char* profile,
                                     fdds::DataReaderListener* l) -> fdds::DataReader* {
    if (!security.enabled) return p.reader(t, profile, l);
    try {
      return p.reader(t, profile, l);
    } catch (const std::runtime_error&) {
      return nullptr;
    }
  };
  impl_->command_reader =
      reader_or_refused(cmd_topic, "command_reader", impl_->command_listener.get());
  impl_->state_reader = reader_or_refused(state_topic, "state_reader", impl_->robot_listener.get());
  reader_or_refused(hmi_topic, "hmi_state_reader", impl_->hmi_listener.get());
  impl_->command_writer = writer_or_refused(cmd_topic, "command_writer");
  impl_->ff_writer = writer_or_refused(ff_topic, "force_feedback_writer");
  // The third party's OperatorControl and LinkStats writers (the attacker of tests/authority,
  // and the check-in of an observer that drives): created on first use, so an observer that
  // never publishes them offers nothing.
  impl_->participant_ptr = &p;
  impl_->secure = security.enabled;
}

bool DdsObserver::command_writer_refused() const { return impl_->command_writer == nullptr; }

int DdsObserver::command_writer_matches() const {
  if (impl_->command_writer == nullptr) return 0;
  fdds::PublicationMatchedStatus st;
  impl_->command_writer->get_publication_matched_status(st);
  // This participant's own command reader always matches its writer.
  return st.current_count - (impl_->command_reader != nullptr ? 1 : 0);
}

std::uint64_t DdsObserver::unauthenticated_participants() const {
  return impl_->participant->unauthenticated_participants();
}

int DdsObserver::robot_state_reader_matches() const {
  if (impl_->state_reader == nullptr) return 0;
  fdds::SubscriptionMatchedStatus st;
  impl_->state_reader->get_subscription_matched_status(st);
  return st.current_count;
}

DdsObserver::~DdsObserver() { impl_->participant.reset(); }

double DdsObserver::now_s() const { return impl_->now_s(); }

std::vector<RobotStateRecord> DdsObserver::robot_states() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->robot;
}

std::vector<HmiStateRecord> DdsObserver::hmi_states() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->hmi;
}

void DdsObserver::record_commands(bool on) {
  impl_->record_commands.store(on, std::memory_order_relaxed);
}

std::vector<CommandRecord> DdsObserver::commands() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->commands;
}

RobotStateRecord DdsObserver::wait_robot(const std::function<bool(const RobotStateRecord&)>& pred,
                                         double timeout_s) const {
  const double end = now_s() + timeout_s;
  std::size_t seen = 0;
  while (now_s() < end) {
    {
      std::lock_guard<std::mutex> lock(impl_->mutex);
      for (; seen < impl_->robot.size(); ++seen) {
        if (pred(impl_->robot[seen])) return impl_->robot[seen];
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  RobotStateRecord none;
  none.t_s = -1.0;
  return none;
}

HmiStateRecord DdsObserver::wait_hmi(const std::function<bool(const HmiStateRecord&)>& pred,
                                     double timeout_s) const {
  const double end = now_s() + timeout_s;
  std::size_t seen = 0;
  while (now_s() < end) {
    {
      std::lock_guard<std::mutex> lock(impl_->mutex);
      for (; seen < impl_->hmi.size(); ++seen) {
        if (pred(impl_->hmi[seen])) return impl_->hmi[seen];
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  HmiStateRecord none;
  none.t_s = -1.0;
  return none;
}

void DdsObserver::publish_command(msg::TeleopCommand& cmd) {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  const std::int64_t now = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
  cmd.header().sample_stamp_realtime_ns(now);
  cmd.header().send_stamp_realtime_ns(now);
  if (impl_->command_writer != nullptr) impl_->command_writer->write(&cmd);
}

void DdsObserver::check_in(std::uint64_t session_id) {
  auto& c = impl_->checkin;
  c.header().session_id(session_id);
  c.header().seq(++impl_->checkin_seq);
  c.estop(false);
  c.session_ended(false);
  publish_operator_control(c);  // stamps it; the writer is made on first use
  impl_->last_checkin_s = impl_->now_s();
}

void DdsObserver::set_checking_in(bool on) { impl_->checking_in = on; }
double DdsObserver::last_checkin_s() const { return impl_->last_checkin_s; }

void DdsObserver::publish_commands(msg::TeleopCommand& cmd, std::uint32_t& seq, double v_mps,
                                   bool arm, int n) {
  for (int i = 0; i < n; ++i) {
    if (seq % 50 == 0 && impl_->checking_in) check_in(cmd.header().session_id());
    cmd.header().seq(++seq);
    cmd.forward_velocity_mps(v_mps);
    cmd.arm_request(arm);
    publish_command(cmd);
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

namespace {
std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}
}  // namespace

void DdsObserver::publish_operator_control(msg::OperatorControl& m) {
  auto& p = *impl_->participant;
  auto* w = impl_->operator_writer != nullptr
                ? impl_->operator_writer
                : impl_->lazy_writer(impl_->operator_writer,
                                     p.topic<msg::OperatorControlPubSubType>(
                                         p.name_of(satyrr::topics::kOperatorControl)),
                                     "operator_control_writer");
  m.header().sample_stamp_realtime_ns(realtime_ns());
  m.header().send_stamp_realtime_ns(m.header().sample_stamp_realtime_ns());
  if (w != nullptr) w->write(&m);
}

bool DdsObserver::operator_control_writer_refused() const {
  return impl_->operator_writer == nullptr;
}

void DdsObserver::publish_link_stats(msg::LinkStats& m) {
  auto& p = *impl_->participant;
  auto* w = impl_->link_stats_writer != nullptr
                ? impl_->link_stats_writer
                : impl_->lazy_writer(
                      impl_->link_stats_writer,
                      p.topic<msg::LinkStatsPubSubType>(p.name_of(satyrr::topics::kLinkStats)),
                      "link_stats_writer");
  m.header().sample_stamp_realtime_ns(realtime_ns());
  m.header().send_stamp_realtime_ns(m.header().sample_stamp_realtime_ns());
  if (w != nullptr) w->write(&m);
}

void DdsObserver::publish_force_feedback(bool valid, double force_x_n, double torque_z_nm) {
  auto& f = impl_->ff;
  f.valid(valid);
  f.force_n({force_x_n, 0.0, 0.0});
  f.torque_nm({0.0, 0.0, torque_z_nm});
  f.header().session_id(77);
  f.header().seq(++impl_->ff_seq);
  if (impl_->ff_writer != nullptr) impl_->ff_writer->write(&f);
}

}  // namespace satyrr::testing
