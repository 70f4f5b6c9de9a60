#pragma once
// The plant node's two time modes, each driving a PlantCycle from its first tick to the end.
//   lockstep:  the tick advances when the active source's command has come in, on DDS's
//              receive thread (the inbox's listener); the calling thread supervises: it reports
//              a reel controller that is gone or slow, fails over to a standby when the active
//              one's writer is gone, reverts a handover whose new source does not answer, and
//              gives up after the peer timeout.
//   real time: the plant's rate group (exec/rate_group.hpp) paces the ticks on CLOCK_MONOTONIC;
//              a command not in by 90 % of the period is late and the last one is held; after
//              failover_ticks such ticks a declared standby that answers takes over. A source
//              nobody named (control_authority.hpp) is counted, never applied.
// Handovers take effect at tick boundaries (control_authority.hpp).

#include <csignal>
#include <cstdint>
#include <string>
#include <vector>

#include "tecs/core/run_result.hpp"
#include "tecs/exec/period_error_histogram.hpp"
#include "tecs/nodes/command_inbox.hpp"
#include "tecs/nodes/plant_authority.hpp"
#include "tecs/nodes/plant_cycle.hpp"

namespace tecs::nodes {

struct DriverContext {
  PlantCycle& cycle;
  const dds::ActuatorCommandReader& commands;
  const dds::StatusWriter& status;
  PlantAuthority& authority;  //!< whose commands are applied (plant_authority.hpp)
  std::size_t segment_count = 0;
  bool want_commands = true;  //!< false: open loop (no reel controller), every drive stopped
  double peer_timeout_s = 10.0;
  double handover_timeout_s = 5.0;  //!< lockstep: a source handed over to must answer within this [s]
  int failover_ticks = 2;           //!< real time: ticks the active source may miss before a standby takes over
  std::int64_t control_period_ns = 0;
  std::int64_t start_ns = 0;                                        //!< when tick 0 is due [CLOCK_MONOTONIC ns]
  const exec::StopFlag* stop = nullptr;                             //!< set by a signal handler
  std::vector<CommandInbox::SourceCount>* source_counts = nullptr;  //!< filled at the run's end: what each source sent
};

//! Both return how the run ended: completed, interrupted at a tick, or failed and why.
core::RunResult run_lockstep(const DriverContext& c);
//! period_errors_ns: the rate group's wake-up errors, for the report.
core::RunResult run_realtime(const DriverContext& c, exec::PeriodErrorHistogram& period_errors_ns);

}  // namespace tecs::nodes
