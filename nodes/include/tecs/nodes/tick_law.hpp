#pragma once
// What a node that answers the plant's ticks (the reel controller, the crawler planner, one you
// bring) declares to the node runtime (tick_node.hpp):
//   inputs     tecs/SensorFrame of every tick, and tecs/Guidance of the tick where its law
//              needs it (TickNodeSpec::reads_guidance, TickLaw::needs_guidance);
//   output     one topic, one sample per tick (NodeOutput: the runtime waits for its reader
//              before taking any input, and reports what it sent again);
//   lifecycle  as the control laws have it (ros2_control's ControllerInterface): activate on
//              the first frame it computes from, a cycle per tick that makes the tick's output or
//              refuses its input (writing nothing), hold (the last safe output again), idle work
//              between cycles, deactivate at the end.
// The runtime does the rest: the run-control handshake, the waits for peers, heartbeats and
// health, held-input accounting and the typed result. It calls the law from one thread at a
// time, under its lock; cycle and hold must be real-time safe (they allocate nothing).

#include <cstdint>
#include <string>

#include "tecs/core/signals.hpp"

namespace tecs::nodes {

//! What a cycle made of its inputs: its output, or a refusal (nothing written) and why.
struct CycleResult {
  bool refused = false;
  std::string why;

  static CycleResult computed() { return {}; }
  static CycleResult refusal(std::string why) { return {true, std::move(why)}; }
};

class TickLaw {
 public:
  virtual ~TickLaw() = default;
  //! Whether tick k's cycle needs the guidance of tick k (read only with reads_guidance).
  virtual bool needs_guidance(std::int64_t tick) const = 0;
  //! Before the first cycle that computes, on its frame.
  virtual void activate(const core::SensorFrame& frame) = 0;
  //! Makes and writes tick frame.tick's output (guidance: null where not needed), or refuses
  //! input it must not use before writing anything.
  virtual CycleResult cycle(const core::SensorFrame& frame, const core::Guidance* guidance) = 0;
  //! Writes the last safe output again, for tick `tick` (sim time time_ns).
  virtual void hold(std::int64_t tick, std::int64_t time_ns) = 0;
  //! Before each cycle, and every 100 ms while waiting (maneuver requests).
  virtual void idle() {}
  //! The run is over (no cycle follows).
  virtual void deactivate() {}
};

//! The node's output topic, as the runtime sees it.
class NodeOutput {
 public:
  virtual ~NodeOutput() = default;
  //! Readers its writer has matched. The node reads no sensor frame before this is at least 1:
  //! the plant starts when its frame readers are there, and the first output must not be
  //! written before anyone can receive it (a volatile sample reaches only matched readers).
  virtual std::uint32_t matched_readers() const = 0;
  //! Bytes its writer has sent again (lost datagrams), for the health report.
  virtual std::uint64_t retransmitted_bytes() const = 0;
};

//! A NodeOutput over any of the dds layer's writers.
template <typename Writer>
class WriterOutput final : public NodeOutput {
 public:
  explicit WriterOutput(const Writer& writer) : writer_(writer) {}
  std::uint32_t matched_readers() const override { return writer_.matched_readers(); }
  std::uint64_t retransmitted_bytes() const override { return writer_.retransmitted_bytes(); }

 private:
  const Writer& writer_;
};

//! The node's declaration.
struct TickNodeSpec {
  std::string name;             //!< its name on tecs/NodeStatus and tecs/RateGroupHealth
  bool reads_guidance = false;  //!< whether it reads tecs/Guidance at all
  //! The first tick it answers: frames of earlier ticks are not used (a controller swapped in at
  //! a tick is activated on that tick's frame). 0: from its first frame on.
  std::int64_t from_tick = 0;
};

}  // namespace tecs::nodes
