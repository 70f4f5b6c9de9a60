#pragma once
// `tecs bridge`: a live view of a running stack in Foxglove Studio. A WebSocket server
// (websocketpp on standalone asio) speaking the Foxglove WebSocket protocol
// (foxglove_protocol.hpp) that advertises every TECS topic of one DDS domain and partition as a
// channel (schema: the IDL text, encoding omgidl; messages: the CDR bytes as DDS carried them)
// and streams the samples of the channels a client subscribed to, with the run's sim time
// (capability "time") from each tecs/SensorFrame.
//
// A topic is read from DDS only once a client has subscribed to it (tecs/SensorFrame, the
// clock, once any client subscribes to anything; tecs/RunControl always: the run's end stops the
// bridge), so a bridge nobody watches costs the loop nothing per tick.
// Bounded: it is a process of its own, so the loop never waits for it; per client it sends at
// most --max-rate messages a wall second per channel (default 100: a lockstep run makes
// thousands a second, more than a plot needs and than a client on the same two cores decodes
// without slowing the loop; 0: all), drops what a client has not taken while
// more than --max-buffered bytes wait in its socket (counted, logged), and closes a client that
// stays behind for --slow-client seconds. It stops after the run's final tick (the plant's last
// tecs/RunControl), a signal, or --duration.

#include <cstdint>
#include <string>
#include <vector>

#include "tecs/nodes/node_options.hpp"

namespace tecs::bridge {

struct BridgeOptions {
  nodes::DdsRun dds;
  std::string address = "127.0.0.1";          //!< where the WebSocket server listens (loopback by default)
  std::uint16_t port = 8765;                  //!< Foxglove's default
  std::vector<std::string> topics;            //!< channels to offer; empty: every TECS topic
  double max_rate_hz = 100.0;                 //!< per client and channel, messages a wall second (decimation); 0: every sample
  std::size_t max_buffered_bytes = 4u << 20;  //!< a client's socket backlog above which its messages are dropped [bytes]
  double slow_client_s = 5.0;                 //!< a client above the backlog this long is closed [s]
  double duration_s = 0.0;                    //!< stop after this many wall seconds (0: with the run) [s]
  double idle_timeout_s = 60.0;               //!< no sample of the run within this: stop, exit 2 (nothing to serve) [s]
  bool stop_on_final_tick = true;
};

//! Serves until the run ends, a signal or the duration. Exit status: 0; 1 error (the port taken,
//! ...); 2 no sample of the run within idle_timeout_s.
int run_bridge(const BridgeOptions& options);

}  // namespace tecs::bridge
