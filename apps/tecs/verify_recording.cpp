#include "verify_recording.hpp"

#include "tecs/core/timing.hpp"

#include "recording_decoders.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/topics.hpp"

namespace tecs::apps {

namespace {

// A decoded sample's fields by path, naming the file, topic and tick of a field not there.
class FieldReader {
 public:
  FieldReader(const std::string& file, const std::vector<cdr::Field>& f, const std::string& topic, std::int64_t tick)
      : file_(file), fields_(f), topic_(topic), tick_(tick) {}
  const cdr::Value& value(const std::string& path) const {
    const cdr::Value* v = find_field(fields_, path);
    if (!v) {
      throw UnusableRecording(file_ + ": " + topic_ + " tick " + std::to_string(tick_) + ": no field " + path + " in the recorded schema");
    }
    return *v;
  }
  double real(const std::string& path) const { return value(path).as_double(); }
  //! How many elements a sequence of structs has: path[0].member, path[1].member, ...
  std::size_t elements(const std::string& path, const std::string& member) const {
    std::size_t n = 0;
    while (find_field(fields_, path + "[" + std::to_string(n) + "]." + member)) ++n;
    return n;
  }
  //! Elements path[0], path[1], ... in order.
  std::vector<double> sequence(const std::string& path) const {
    std::vector<double> out;
    for (const auto& f : fields_) {
      if (f.path.rfind(path + "[", 0) == 0) out.push_back(f.value.as_double());
    }
    return out;
  }

 private:
  const std::string& file_;
  const std::vector<cdr::Field>& fields_;
  const std::string& topic_;
  std::int64_t tick_;
};

core::SensorFrame frame_of(const FieldReader& r, const cdr::StampValue& stamp, const core::Scenario& sc, const std::string& file) {
  const std::size_t segments = r.elements("segments", "tension_N");
  const std::size_t bodies = r.elements("bodies", "position_m[0]");
  if (segments != sc.segments.size() || bodies != sc.bodies.size()) {
    throw UnusableRecording(file + ": tecs/SensorFrame tick " + std::to_string(stamp.tick) + ": " + std::to_string(segments) +
                            " segments and " + std::to_string(bodies) + " bodies, but the scenario has " +
                            std::to_string(sc.segments.size()) + " and " + std::to_string(sc.bodies.size()) + " (the wrong --scenario?)");
  }
  core::SensorFrame f;
  f.tick = stamp.tick;
  f.time_ns = stamp.time_ns;
  f.segments.resize(segments);
  for (std::size_t j = 0; j < segments; ++j) {
    const std::string at = "segments[" + std::to_string(j) + "].";
    f.segments[j] = {.tension_N = r.real(at + "tension_N"),
                     .deployed_length_m = r.real(at + "deployed_length_m"),
                     .reel_rate_m_per_s = r.real(at + "reel_rate_m_per_s"),
                     .measured_length_m = r.real(at + "measured_length_m"),
                     .temperature_K = r.real(at + "temperature_K")};
  }
  f.bodies.resize(bodies);
  for (std::size_t i = 0; i < bodies; ++i) {
    const std::string at = "bodies[" + std::to_string(i) + "].";
    for (int k = 0; k < 3; ++k) {
      f.bodies[i].position_m[k] = r.real(at + "position_m[" + std::to_string(k) + "]");
      f.bodies[i].velocity_m_per_s[k] = r.real(at + "velocity_m_per_s[" + std::to_string(k) + "]");
    }
  }
  f.crawler_travel_m = r.real("crawler_travel_m");
  f.crawler_rate_m_per_s = r.real("crawler_rate_m_per_s");
  f.orbit_rate_rad_per_s = r.real("orbit_rate_rad_per_s");
  return f;
}

core::Guidance guidance_of(const FieldReader& r, const cdr::StampValue& stamp) {
  core::Guidance g;
  g.tick = stamp.tick;
  g.planned_from_tick = static_cast<std::int64_t>(r.value("planned_from_tick").i);
  g.crawler_rate_m_per_s = r.real("crawler_rate_m_per_s");
  g.planned_travel_m = r.real("planned_travel_m");
  g.planned_speed_m_per_s = r.real("planned_speed_m_per_s");
  g.reel_feedforward_m_per_s = r.sequence("reel_feedforward_m_per_s");
  g.phase = static_cast<core::CrawlPhase>(r.value("phase").i);
  return g;
}

}  // namespace

core::Scenario recorded_scenario(recording::McapReader& reader, RecordingDecoders& decoders, const std::string& file) {
  std::optional<core::Scenario> scenario;
  std::vector<cdr::Field> fields;
  recording::MessageFilter f;
  f.topics = {"tecs/Scenario"};
  reader.for_each_message(f, [&](const recording::MessageView& m) {
    if (scenario) return;
    decoders.decode(m, fields);
    const cdr::Value* yaml = find_field(fields, "yaml");
    if (!yaml || yaml->kind != cdr::Value::Kind::text) throw UnusableRecording(file + ": tecs/Scenario has no yaml text");
    scenario = core::parse_scenario(yaml->s, file + ": tecs/Scenario");
  });
  if (!scenario) throw UnusableRecording(file + ": no tecs/Scenario sample: pass --scenario FILE");
  return *scenario;
}

// A decimated recording (--record-every N > 1) cannot be verified: the controllers and the
// planner carry state from tick to tick (filters, the servo's integrators, the maneuver's
// clock), so fed every Nth tick they would diverge from the very law that made it.
void refuse_decimated(const recording::McapReader& reader, const std::string& file) {
  for (const auto& [id, channel] : reader.channels()) {
    const auto every = channel.metadata.find("tecs.record_every");
    if (every == channel.metadata.end() || every->second == "1") continue;
    throw UnusableRecording(file + ": decimated (" + channel.topic + " recorded every " + every->second +
                            " ticks, --record-every): a controller or planner carries state from tick to tick and cannot be fed "
                            "every " +
                            every->second + "th tick; record with --record-every 1 (the default) to verify");
  }
}

RecordedRun read_recorded_run(const std::string& file, const std::string& scenario_path, const std::string& source) {
  recording::McapReader reader = open_recording(file, "tecs verify");
  RecordingDecoders decoders(file);
  RecordedRun run;
  run.scenario = scenario_path.empty() ? recorded_scenario(reader, decoders, file) : core::load_scenario(scenario_path);
  std::vector<cdr::Field> fields;
  recording::MessageFilter filter;
  filter.topics = {"tecs/SensorFrame", "tecs/Guidance", "tecs/ActuatorCommand"};
  std::map<std::string, std::uint64_t> counts;
  const auto read_error = reader.for_each_message(filter, [&](const recording::MessageView& m) {
    decoders.decode(m, fields);
    const std::string& topic = m.channel.topic;
    ++counts[topic];
    const cdr::StampValue stamp = cdr::read_stamp(m.data);
    const FieldReader r(file, fields, topic, stamp.tick);
    if (topic == "tecs/SensorFrame") {
      if (stamp.tick >= core::control_timing(run.scenario.simulation).ticks) return;  // the final state: nobody answers it
      if (!run.frames.emplace(stamp.tick, frame_of(r, stamp, run.scenario, file)).second) {
        throw UnusableRecording(file + ": tecs/SensorFrame tick " + std::to_string(stamp.tick) + " is recorded twice");
      }
    } else if (topic == "tecs/Guidance") {
      run.guidance[stamp.tick] = guidance_of(r, stamp);
    } else {
      const cdr::Value& from = r.value("source");
      if (from.kind != cdr::Value::Kind::text || from.s != source) return;  // another controller's (a standby, one swapped in)
      if (run.commands.count(stamp.tick)) return;
      RecordedCommand& c = run.commands[stamp.tick];
      c.command.tick = stamp.tick;
      c.command.reel_rate_m_per_s = r.sequence("reel_rate_m_per_s");
      c.command.crawler_rate_m_per_s = r.real("crawler_rate_m_per_s");
      c.held = r.value("origin").i == static_cast<std::int64_t>(dds::CommandOrigin::held);
    }
  });
  run.complete = reader.data_complete();
  refuse_decimated(reader, file);  // its channels are all known now, also in a recording cut short
  if (read_error && run.complete) throw UnusableRecording(read_error->to_string());
  if (!counts["tecs/SensorFrame"]) throw UnusableRecording(file + ": no tecs/SensorFrame samples");
  return run;
}

}  // namespace tecs::apps
