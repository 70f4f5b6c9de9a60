#include "mcap_run_reader.hpp"

#include <array>
#include <map>
#include <numeric>

#include "recording_decoders.hpp"
#include "tecs/core/scenario_loader.hpp"
#include "tecs/core/timing.hpp"
#include "tecs/dds/codec.hpp"
#include "verify_recording.hpp"

namespace tecs::apps {

namespace {

namespace fs = std::filesystem;

// The recording's decimation of the per-tick topics (the channel's tecs.record_every; 1 if none).
std::int64_t record_every_of(const recording::Channel& c) {
  const auto it = c.metadata.find("tecs.record_every");
  if (it == c.metadata.end()) return 1;
  try {
    return std::max<std::int64_t>(1, std::stoll(it->second));
  } catch (const std::exception&) {
    return 1;
  }
}

// The columns, and where each frame's fields are (by path, found once: a schema's fields come
// in one order).
class FrameColumns {
 public:
  FrameColumns(const core::Scenario& sc, analysis::RunData& run) : sc_(sc), run_(run) {
    add("time", "s");
    add("tick", "");
    for (const auto& b : sc.bodies) {
      for (const char* axis : {"x", "y", "z"}) add(b.name + ".cmrf_" + axis, "m");
      for (const char* axis : {"front", "side", "long"}) add(b.name + ".sf_" + axis, "m/s^2");
    }
    for (const auto& s : sc.segments) {
      add(s.name + ".length", "m");
      add(s.name + ".deployed_length", "m");
      add(s.name + ".tension", "N");
      add(s.name + ".temperature", "K");
      add(s.name + ".reel_rate", "m/s");
    }
    add("crawler.travel", "m");
    add("crawler.rate", "m/s");
    double mass_kg = 0.0;
    for (const auto& b : sc.bodies) mass_kg += b.mass_kg;
    for (const auto& b : sc.bodies) weights_.push_back(b.mass_kg / mass_kg);
  }

  void add_frame(const std::vector<cdr::Field>& fields, std::int64_t tick, double time_s, const std::string& file) {
    if (index_.empty()) {
      for (std::size_t i = 0; i < fields.size(); ++i) index_[fields[i].path] = i;
    }
    auto value = [&](const std::string& path) {
      const auto it = index_.find(path);
      if (it == index_.end() || it->second >= fields.size() || fields[it->second].path != path) {
        throw analysis::RunDataError(file + ": tecs/SensorFrame tick " + std::to_string(tick) + ": no field " + path +
                                     " (the scenario has " + std::to_string(sc_.bodies.size()) + " bodies and " +
                                     std::to_string(sc_.segments.size()) + " segments: the wrong --scenario?)");
      }
      return fields[it->second].value.as_double();
    };
    std::size_t c = 0;
    run_.columns[c++].push_back(time_s);
    run_.columns[c++].push_back(static_cast<double>(tick));
    std::vector<std::array<double, 3>> position(sc_.bodies.size());
    std::array<double, 3> cm{0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < sc_.bodies.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        position[i][k] = value("bodies[" + std::to_string(i) + "].position_m[" + std::to_string(k) + "]");
        cm[k] += weights_[i] * position[i][k];
      }
    }
    for (std::size_t i = 0; i < sc_.bodies.size(); ++i) {
      for (int k = 0; k < 3; ++k) run_.columns[c++].push_back(position[i][k] - cm[k]);
      for (int k = 0; k < 3; ++k) {
        run_.columns[c++].push_back(value("bodies[" + std::to_string(i) + "].specific_force_m_per_s2[" + std::to_string(k) + "]"));
      }
    }
    for (std::size_t j = 0; j < sc_.segments.size(); ++j) {
      const std::string at = "segments[" + std::to_string(j) + "].";
      for (const char* field : {"measured_length_m", "deployed_length_m", "tension_N", "temperature_K", "reel_rate_m_per_s"}) {
        run_.columns[c++].push_back(value(at + field));
      }
    }
    run_.columns[c++].push_back(value("crawler_travel_m"));
    run_.columns[c++].push_back(value("crawler_rate_m_per_s"));
  }

 private:
  void add(const std::string& quantity, const std::string& unit) {
    run_.column_names.push_back(unit.empty() ? quantity : quantity + "[" + unit + "]");
    run_.columns.emplace_back();
  }

  const core::Scenario& sc_;
  analysis::RunData& run_;
  std::vector<double> weights_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace

bool McapRunReader::accepts(const fs::path& path) const { return fs::is_regular_file(path) && path.extension() == ".mcap"; }

analysis::RunData McapRunReader::read(const fs::path& path, const std::optional<fs::path>& scenario_file) const {
  const std::string file = path.string();
  recording::McapReader reader = open_recording(file, "tecs analyze");
  RecordingDecoders decoders(file);
  analysis::RunData run;
  run.source = file + " (tecs/SensorFrame)";
  try {
    run.scenario = scenario_file ? core::load_scenario(scenario_file->string()) : recorded_scenario(reader, decoders, file);
  } catch (const UnusableRecording& e) {
    throw analysis::RunDataError(std::string(e.what()) + " (tecs analyze FILE --scenario SCENARIO.yaml)");
  }
  if (scenario_file) run.scenario_file = scenario_file->string();
  const core::Scenario& sc = *run.scenario;
  run.scenario_name = sc.name;
  for (const auto& s : sc.segments) {
    if (s.beads > 0) {
      run.notes.emplace_back(
          "the tethers have mass (beads): the CMRF positions are relative to the bodies' centre of mass, without the beads");
      break;
    }
  }
  const core::Timing timing = core::control_timing(sc.simulation);
  FrameColumns columns(sc, run);
  std::optional<std::int64_t> stride;
  std::vector<cdr::Field> fields;
  recording::MessageFilter filter;
  filter.topics = {"tecs/SensorFrame", "tecs/RunControl"};
  const auto error = reader.for_each_message(filter, [&](const recording::MessageView& m) {
    decoders.decode(m, fields);
    const cdr::StampValue stamp = cdr::read_stamp(m.data);
    if (m.channel.topic == "tecs/RunControl") {
      const cdr::Value* final_tick = find_field(fields, "final_tick");
      const cdr::Value* state = find_field(fields, "state");
      if (final_tick && final_tick->b && state)
        run.status = static_cast<dds::RunState>(static_cast<std::int32_t>(state->as_double())) == dds::RunState::finished
                         ? "completed"
                         : "ended at tick " + std::to_string(stamp.tick);
      return;
    }
    if (!stride) {
      const std::int64_t every = record_every_of(m.channel);
      stride = std::lcm(every, timing.ticks_per_output);
      if (*stride != timing.ticks_per_output) {
        run.notes.push_back("recorded every " + std::to_string(every) + " ticks: rows every " + std::to_string(*stride) +
                            " ticks, where the run's output folder has them every " + std::to_string(timing.ticks_per_output));
      }
    }
    if (stamp.tick % *stride != 0) return;
    columns.add_frame(fields, stamp.tick, static_cast<double>(stamp.time_ns) * 1e-9, file);
  });
  if (error) run.notes.push_back(error->to_string() + ": the rows end there");
  if (run.rows() == 0) throw analysis::RunDataError(file + ": no tecs/SensorFrame sample at the output interval: nothing to analyse");
  if (run.status.empty()) run.notes.push_back(file + ": no final tecs/RunControl: a run still going, or stopped hard");
  return run;
}

}  // namespace tecs::apps
