// `tecs bridge`: a running stack's topics, live, in Foxglove Studio (apps/bridge/bridge_server.hpp).
#include <memory>

#include "commands.hpp"
#include "tecs/bridge/bridge_server.hpp"
#include "tecs/core/node_names.hpp"
#include "tecs/nodes/cli_checks.hpp"
#include "tecs/nodes/node_options.hpp"

namespace tecs::apps {

CommandRunner add_bridge_command(CLI::App& app) {
  auto opt = std::make_shared<bridge::BridgeOptions>();
  auto* cmd = app.add_subcommand(
      "bridge",
      "Serve a running stack's topics to Foxglove Studio (Open connection -> Foxglove WebSocket ->\n"
      "ws://localhost:PORT): every TECS topic as a channel (omgidl schema, cdr messages), the run's sim time as\n"
      "the clock. A slow client is dropped from, never waited for. Stops with the run, on Ctrl-C or --duration.\n"
      "Example: tecs bridge --domain 17 --partition tecs-123-456 --port 8765   (tecs launch --live 8765 does it for you)");
  nodes::add_dds_options(*cmd, opt->dds, std::string(core::names::kBridge));
  cmd->add_option("--port", opt->port, "TCP port of the WebSocket server")->capture_default_str();
  cmd->add_option("--address", opt->address, "Address to listen on (default loopback only)")->capture_default_str();
  cmd->add_option("--topics", opt->topics, "Topics to offer (default: every TECS topic)");
  cmd->add_option("--max-rate", opt->max_rate_hz, "Per client and channel, at most this many messages a wall second (0: all)")
      ->check(nodes::non_negative_number())
      ->capture_default_str();
  cmd->add_option("--max-buffered", opt->max_buffered_bytes, "Bytes waiting in a client's socket above which its messages are dropped")
      ->capture_default_str();
  cmd->add_option("--slow-client", opt->slow_client_s, "Seconds a client may stay above --max-buffered before it is closed")
      ->check(nodes::positive_number())
      ->capture_default_str();
  cmd->add_option("--duration", opt->duration_s, "Stop after this many wall seconds (default: with the run)")
      ->check(nodes::non_negative_number());
  cmd->add_option("--idle-timeout", opt->idle_timeout_s, "Give up (exit 2) when no sample of the run comes in within this many seconds")
      ->check(nodes::positive_number())
      ->capture_default_str();
  return [opt] { return bridge::run_bridge(*opt); };
}

}  // namespace tecs::apps
