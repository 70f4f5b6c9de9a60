#pragma once
// The Foxglove WebSocket protocol, server side (subprotocol foxglove.websocket.v1,
// github.com/foxglove/ws-protocol docs/spec.md), as far as a live view of TECS needs it: the
// JSON text messages a server sends (serverInfo, advertise, status) and reads (subscribe,
// unsubscribe), and the binary frames it sends (message data, time). No sockets, no DDS:
// apps/bridge/bridge_server.cpp wires it to websocketpp and the run's topics.
// Binary frames, little-endian: message data = op 0x01, u32 subscription id, u64 log time [ns],
// the message's bytes (for TECS: CDR with its 4-byte encapsulation header, as DDS carried it);
// time = op 0x02, u64 time [ns] (the run's sim time: capability "time").

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <variant>
#include <vector>

namespace tecs::bridge {

inline constexpr const char* kSubprotocol = "foxglove.websocket.v1";

struct ChannelInfo {
  std::uint32_t id = 0;
  std::string topic;        //!< "tecs/SensorFrame"
  std::string schema_name;  //!< "tecs::msg::SensorFrame"
  std::string schema;       //!< the IDL text (every type the schema uses)
  std::string encoding = "cdr";
  std::string schema_encoding = "omgidl";
};

std::string server_info_json(const std::string& name, const std::map<std::string, std::string>& metadata, const std::string& session_id);
std::string advertise_json(const std::vector<ChannelInfo>& channels);
//! level: 0 info, 1 warning, 2 error.
std::string status_json(int level, const std::string& message);

struct Subscribe {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> subscriptions;  //!< {subscription id, channel id}
};
struct Unsubscribe {
  std::vector<std::uint32_t> subscription_ids;
};
struct Ignored {
  std::string op;  //!< a client operation this server does not offer (advertise, ...)
};
using ClientMessage = std::variant<Subscribe, Unsubscribe, Ignored>;

//! Parses a client's text message; throws std::invalid_argument saying what is wrong with it.
ClientMessage parse_client_message(const std::string& text);

//! The message-data frame (op 0x01) of one message.
std::vector<std::byte> message_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns, std::span<const std::byte> data);
//! The time frame (op 0x02).
std::vector<std::byte> time_frame(std::uint64_t time_ns);

}  // namespace tecs::bridge
