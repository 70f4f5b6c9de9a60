#include "tecs/dds/codec.hpp"

#include <ctime>
#include <string>
#include <utility>

namespace tecs::dds {

namespace {
dds_sequence_double as_sequence(const std::vector<double>& v) {
  dds_sequence_double s;
  s._maximum = static_cast<uint32_t>(v.size());
  s._length = static_cast<uint32_t>(v.size());
  s._buffer = const_cast<double*>(v.data());  // not owned: the sample is written before v dies
  s._release = false;
  return s;
}
std::vector<double> from_sequence(const dds_sequence_double& s) { return std::vector<double>(s._buffer, s._buffer + s._length); }
std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
}
}  // namespace

TelemetryWriters::TelemetryWriters(const Domain& d, std::size_t segment_count, std::size_t body_count)
    : segments(d), accel(d), nav(d), tick(d) {
  for (std::size_t j = 0; j < segment_count; ++j) {
    tecs_msg_SegmentTelemetry key{};
    key.segment = static_cast<uint32_t>(j);
    segments.register_instance(key);
  }
  for (std::size_t i = 0; i < body_count; ++i) {
    tecs_msg_AccelSample accel_key{};
    accel_key.body = static_cast<uint32_t>(i);
    accel.register_instance(accel_key);
    tecs_msg_NavSample nav_key{};
    nav_key.body = static_cast<uint32_t>(i);
    nav.register_instance(nav_key);
  }
}

void publish_telemetry(const TelemetryWriters& w, const core::SensorFrame& f,
                       const std::vector<Eigen::Vector3d>& sf, const TickHealth& health, bool final_tick) {
  // The per-instance topics are volatile: a sample written while no reader is matched reaches
  // nobody, so it is not made at all (the nodes read PlantTick; recorders and tools these).
  const bool segments_read = w.segments.matched_readers() > 0;
  const bool accel_read = w.accel.matched_readers() > 0;
  const bool nav_read = w.nav.matched_readers() > 0;
  for (std::size_t j = 0; segments_read && j < f.segments.size(); ++j) {
    const auto& s = f.segments[j];
    tecs_msg_SegmentTelemetry m{};
    m.segment = static_cast<uint32_t>(j);
    m.stamp.tick = f.tick;
    m.stamp.time_ns = f.time_ns;
    m.tension_N = s.tension_N;
    m.deployed_length_m = s.deployed_length_m;
    m.measured_length_m = s.measured_length_m;
    m.reel_rate_m_per_s = s.reel_rate_m_per_s;
    m.temperature_K = s.temperature_K;
    m.feedforward_rate_m_per_s = s.feedforward_rate_m_per_s;
    w.segments.write(m);
  }
  for (std::size_t i = 0; i < f.bodies.size(); ++i) {
    tecs_msg_AccelSample a{};
    a.body = static_cast<uint32_t>(i);
    a.stamp.tick = f.tick;
    a.stamp.time_ns = f.time_ns;
    a.front_m_per_s2 = sf.at(i).x();
    a.side_m_per_s2 = sf.at(i).y();
    a.longitudinal_m_per_s2 = sf.at(i).z();
    if (accel_read) w.accel.write(a);
    tecs_msg_NavSample n{};
    n.body = static_cast<uint32_t>(i);
    n.stamp.tick = f.tick;
    n.stamp.time_ns = f.time_ns;
    for (int k = 0; k < 3; ++k) {
      n.position_m[k] = f.bodies[i].position_m[k];
      n.velocity_m_per_s[k] = f.bodies[i].velocity_m_per_s[k];
    }
    if (nav_read) w.nav.write(n);
  }
  tecs_msg_PlantTick t{};
  t.stamp.tick = f.tick;
  t.stamp.time_ns = f.time_ns;
  t.crawler_travel_m = f.crawler_travel_m;
  t.crawler_rate_m_per_s = f.crawler_rate_m_per_s;
  t.orbit_rate_rad_per_s = f.orbit_rate_rad_per_s;
  // The whole frame again, in the one sample the controller nodes read.
  std::vector<tecs_msg_SegmentState>& segments = w.segment_states;
  segments.resize(f.segments.size());
  for (std::size_t j = 0; j < f.segments.size(); ++j) {
    const auto& s = f.segments[j];
    segments[j] = {s.tension_N,     s.deployed_length_m, s.measured_length_m, s.reel_rate_m_per_s,
                   s.temperature_K, s.feedforward_rate_m_per_s};
  }
  std::vector<tecs_msg_BodyState>& bodies = w.body_states;
  bodies.resize(f.bodies.size());
  for (std::size_t i = 0; i < f.bodies.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      bodies[i].position_m[k] = f.bodies[i].position_m[k];
      bodies[i].velocity_m_per_s[k] = f.bodies[i].velocity_m_per_s[k];
      bodies[i].specific_force_m_per_s2[k] = sf.at(i)[k];
    }
  }
  // Not owned: the writer's vectors, written out before the next tick reuses them.
  t.segments = {static_cast<uint32_t>(segments.size()), static_cast<uint32_t>(segments.size()), segments.data(), false};
  t.bodies = {static_cast<uint32_t>(bodies.size()), static_cast<uint32_t>(bodies.size()), bodies.data(), false};
  t.late_commands = health.late_commands;
  t.overruns = health.overruns;
  t.max_cycle_ns = health.max_cycle_ns;
  t.period_error_ns = health.period_error_ns;
  t.final_tick = final_tick;
  w.tick.write(t);
  // Each writer queues its own batch: flush them in writing order, the marker last.
  if (segments_read) w.segments.flush();
  if (accel_read) w.accel.flush();
  if (nav_read) w.nav.flush();
  w.tick.flush();
}

core::SensorFrame frame_from_msg(const tecs_msg_PlantTick& t) {
  core::SensorFrame f;
  f.tick = t.stamp.tick;
  f.time_ns = t.stamp.time_ns;
  f.segments.resize(t.segments._length);
  for (std::uint32_t j = 0; j < t.segments._length; ++j) {
    const tecs_msg_SegmentState& s = t.segments._buffer[j];
    f.segments[j] = {s.tension_N, s.deployed_length_m, s.reel_rate_m_per_s, s.measured_length_m, s.temperature_K,
                     s.feedforward_rate_m_per_s};
  }
  f.bodies.resize(t.bodies._length);
  for (std::uint32_t i = 0; i < t.bodies._length; ++i) {
    const tecs_msg_BodyState& b = t.bodies._buffer[i];
    for (int k = 0; k < 3; ++k) {
      f.bodies[i].position_m[k] = b.position_m[k];
      f.bodies[i].velocity_m_per_s[k] = b.velocity_m_per_s[k];
    }
  }
  f.crawler_travel_m = t.crawler_travel_m;
  f.crawler_rate_m_per_s = t.crawler_rate_m_per_s;
  f.orbit_rate_rad_per_s = t.orbit_rate_rad_per_s;
  return f;
}

void write_reel_command(const Writer<tecs_msg_ReelCommand>& w, const core::ReelCommand& cmd, std::int64_t time_ns) {
  tecs_msg_ReelCommand m{};
  m.stamp.tick = cmd.tick;
  m.stamp.time_ns = time_ns;
  m.reel_rate_m_per_s = as_sequence(cmd.reel_rate_m_per_s);
  m.crawler_rate_m_per_s = cmd.crawler_rate_m_per_s;
  w.write(m);
}

core::ReelCommand from_msg(const tecs_msg_ReelCommand& m) {
  core::ReelCommand c;
  c.tick = m.stamp.tick;
  c.reel_rate_m_per_s = from_sequence(m.reel_rate_m_per_s);
  c.crawler_rate_m_per_s = m.crawler_rate_m_per_s;
  return c;
}

void write_crawler_command(const Writer<tecs_msg_CrawlerCommand>& w, const core::CrawlerCommand& cmd, std::int64_t time_ns) {
  tecs_msg_CrawlerCommand m{};
  m.stamp.tick = cmd.tick;
  m.stamp.time_ns = time_ns;
  m.crawler_rate_m_per_s = cmd.crawler_rate_m_per_s;
  m.planned_travel_m = cmd.planned_travel_m;
  m.planned_speed_m_per_s = cmd.planned_speed_m_per_s;
  m.reel_feedforward_m_per_s = as_sequence(cmd.reel_feedforward_m_per_s);
  m.phase = static_cast<int32_t>(cmd.phase);
  w.write(m);
}

core::CrawlerCommand from_msg(const tecs_msg_CrawlerCommand& m) {
  core::CrawlerCommand c;
  c.tick = m.stamp.tick;
  c.crawler_rate_m_per_s = m.crawler_rate_m_per_s;
  c.planned_travel_m = m.planned_travel_m;
  c.planned_speed_m_per_s = m.planned_speed_m_per_s;
  c.reel_feedforward_m_per_s = from_sequence(m.reel_feedforward_m_per_s);
  c.phase = static_cast<core::CrawlPhase>(m.phase);
  return c;
}

tecs_msg_ManeuverRequest to_msg(const core::Maneuver& m, std::int64_t request_id) {
  tecs_msg_ManeuverRequest r{};
  r.request_id = request_id;
  r.start_s = m.start_s;
  r.by_g_level = m.target_g_level.has_value();
  r.target = m.target_g_level ? *m.target_g_level : m.target_distance_m.value_or(0.0);
  r.alpha_per_s = m.alpha_per_s;
  r.gamma = m.gamma;
  r.chi = m.chi;
  r.cutoff_m = m.cutoff_m;
  r.compensate_center_of_mass = m.compensate_center_of_mass;
  return r;
}

core::Maneuver from_msg(const tecs_msg_ManeuverRequest& r) {
  core::Maneuver m;
  m.start_s = r.start_s;
  if (r.by_g_level) m.target_g_level = r.target;
  else m.target_distance_m = r.target;
  m.alpha_per_s = r.alpha_per_s;
  m.gamma = r.gamma;
  m.chi = r.chi;
  m.cutoff_m = r.cutoff_m;
  m.compensate_center_of_mass = r.compensate_center_of_mass;
  return m;
}

namespace {
// The sample that names a node's NodeStatus instance (its key; the strings must not be null).
tecs_msg_NodeStatus status_key(const std::string& node) {
  tecs_msg_NodeStatus key{};
  key.node = const_cast<char*>(node.c_str());
  key.message = const_cast<char*>("");
  return key;
}
}  // namespace

StatusWriter::StatusWriter(const Domain& domain, std::string node) : writer_(domain), node_(std::move(node)) {
  writer_.register_instance(status_key(node_));
}

bool StatusWriter::holds_instance() const { return writer_.holds_instance(status_key(node_)); }

void StatusWriter::write(std::int64_t tick, NodeState state, const std::string& message) const {
  tecs_msg_NodeStatus s = status_key(node_);
  s.stamp.tick = tick;
  s.wall_time_ns = monotonic_ns();
  s.state = static_cast<int32_t>(state);
  s.message = const_cast<char*>(message.c_str());
  writer_.write(s);
  writer_.flush();  // at once, also in a process that batches its writes (the plant)
}

}  // namespace tecs::dds
