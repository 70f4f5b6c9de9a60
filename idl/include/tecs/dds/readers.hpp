#pragma once
// The readers the nodes and tools take the contract's topics with, and the scenario's writer:
// each sample handed over as it came off DDS (on loan while the callback runs), its stamp read
// and its payload decoded into the caller's storage by the core<->IDL mapping (codec.hpp), so
// that no C type of tecs.idl leaves this layer and a per-tick take allocates nothing once the
// storage is sized.

#include <cstdint>
#include <string>
#include <string_view>

#include "tecs/core/scenario.hpp"
#include "tecs/dds/codec.hpp"
#include "tecs/dds/endpoints.hpp"

namespace tecs::dds {

//! A sample on loan: its tick, and its payload decoded into the caller's storage.
template <typename Msg>
class Received {
 public:
  explicit Received(const Msg& m) : m_(m) {}
  std::int64_t tick() const { return m_.stamp.tick; }
  std::int64_t time_ns() const { return m_.stamp.time_ns; }
  template <typename Out>
  void decode(Out& out) const {
    from_msg(m_, out);
  }

 protected:
  const Msg& m_;
};

using ReceivedFrame = Received<tecs_msg_SensorFrame>;
using ReceivedGuidance = Received<tecs_msg_Guidance>;

//! An actuator command on loan: also its source and its origin.
class ReceivedCommand : public Received<tecs_msg_ActuatorCommand> {
 public:
  using Received::Received;
  std::string_view source() const { return m_.source ? m_.source : ""; }
  CommandOrigin origin() const { return static_cast<CommandOrigin>(m_.origin); }
};

//! A reader of one of the contract's per-tick topics: each(const Sample&) for every sample come.
template <typename Msg, typename Sample>
class TickReader {
 public:
  //! keep_all: every sample kept until taken (a tool's reader; endpoints.hpp Reader).
  explicit TickReader(const Domain& domain, bool keep_all = false) : reader_(domain, keep_all) {}
  template <typename Each>
  int take(Each&& each) const {
    return reader_.take([&](const Msg& m) { each(Sample(m)); });
  }
  //! As take, with each(sample, writer): the handle of the writer that wrote it.
  template <typename Each>
  int take_with_writer(Each&& each) const {
    return reader_.take_with_writer([&](const Msg& m, dds_instance_handle_t writer) { each(Sample(m), writer); });
  }
  bool writer_matched(dds_instance_handle_t writer) const { return reader_.writer_matched(writer); }
  std::uint32_t matched_writers() const { return reader_.matched_writers(); }
  dds_entity_t handle() const { return reader_.handle(); }

 private:
  Reader<Msg> reader_;
};

using SensorFrameReader = TickReader<tecs_msg_SensorFrame, ReceivedFrame>;
using GuidanceReader = TickReader<tecs_msg_Guidance, ReceivedGuidance>;
using ActuatorCommandReader = TickReader<tecs_msg_ActuatorCommand, ReceivedCommand>;

//! One tecs/RunControl sample.
struct RunControlSample {
  std::int64_t tick = 0;
  RunState state = RunState::starting;
  std::int64_t ticks = 0;
  std::int64_t control_period_ns = 0;
  TimeMode mode = TimeMode::lockstep;
  bool final_tick = false;
  std::string message;
};

class RunControlReader {
 public:
  explicit RunControlReader(const Domain& domain) : reader_(domain) {}
  //! each(const RunControlSample&) for every sample come.
  template <typename Each>
  int take(Each&& each) const {
    return reader_.take([&](const tecs_msg_RunControl& m) {
      each(RunControlSample{m.stamp.tick, static_cast<RunState>(m.state), m.ticks, m.control_period_ns, static_cast<TimeMode>(m.mode),
                            m.final_tick, m.message ? m.message : ""});
    });
  }
  dds_entity_t handle() const { return reader_.handle(); }

 private:
  Reader<tecs_msg_RunControl> reader_;
};

//! tecs/Scenario (transient-local): the run's scenario, for nodes that configure from it.
class ScenarioWriter {
 public:
  explicit ScenarioWriter(const Domain& domain) : writer_(domain) {}
  //! Writes and sends at once; tick: the run's first (0), or -1 before it (a recorder's).
  void write(const std::string& name, const std::string& yaml, std::int64_t tick = 0) const;
  void write(const core::Scenario& scenario, const std::string& yaml) const { write(scenario.name, yaml); }

 private:
  Writer<tecs_msg_ScenarioText> writer_;
};

class ScenarioReader {
 public:
  explicit ScenarioReader(const Domain& domain) : reader_(domain) {}
  //! each(yaml) for every sample come with a text.
  template <typename Each>
  int take(Each&& each) const {
    return reader_.take([&](const tecs_msg_ScenarioText& t) {
      if (t.yaml) each(std::string_view(t.yaml));
    });
  }

 private:
  Reader<tecs_msg_ScenarioText> reader_;
};

}  // namespace tecs::dds
