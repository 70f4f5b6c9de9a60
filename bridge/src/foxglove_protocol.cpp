#include "tecs/bridge/foxglove_protocol.hpp"

#include <cstring>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace tecs::bridge {

namespace {

void put_u32(std::vector<std::byte>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::byte>((v >> (8 * i)) & 0xFFu));
}
void put_u64(std::vector<std::byte>& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::byte>((v >> (8 * i)) & 0xFFu));
}

std::uint32_t id_of(const nlohmann::json& j, const char* key, const std::string& op) {
  if (!j.contains(key) || !j.at(key).is_number_unsigned()) {
    throw std::invalid_argument(op + ": \"" + key + "\" must be a non-negative integer");
  }
  return j.at(key).get<std::uint32_t>();
}

}  // namespace

std::string server_info_json(const std::string& name, const std::map<std::string, std::string>& metadata, const std::string& session_id) {
  return nlohmann::json{{"op", "serverInfo"},   {"name", name},           {"capabilities", {"time"}}, {"supportedEncodings", {"cdr"}},
                        {"metadata", metadata}, {"sessionId", session_id}}
      .dump();
}

std::string advertise_json(const std::vector<ChannelInfo>& channels) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schema", c.schema},
                    {"schemaEncoding", c.schema_encoding}});
  }
  return nlohmann::json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string status_json(int level, const std::string& message) {
  return nlohmann::json{{"op", "status"}, {"level", level}, {"message", message}}.dump();
}

ClientMessage parse_client_message(const std::string& text) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object()) throw std::invalid_argument("not a JSON object");
  if (!j.contains("op") || !j.at("op").is_string()) throw std::invalid_argument("no \"op\"");
  const std::string op = j.at("op").get<std::string>();
  if (op == "subscribe") {
    if (!j.contains("subscriptions") || !j.at("subscriptions").is_array())
      throw std::invalid_argument("subscribe: no \"subscriptions\" array");
    Subscribe s;
    for (const auto& e : j.at("subscriptions")) s.subscriptions.emplace_back(id_of(e, "id", op), id_of(e, "channelId", op));
    return s;
  }
  if (op == "unsubscribe") {
    if (!j.contains("subscriptionIds") || !j.at("subscriptionIds").is_array())
      throw std::invalid_argument("unsubscribe: no \"subscriptionIds\" array");
    Unsubscribe u;
    for (const auto& e : j.at("subscriptionIds")) {
      if (!e.is_number_unsigned()) throw std::invalid_argument("unsubscribe: ids must be non-negative integers");
      u.subscription_ids.push_back(e.get<std::uint32_t>());
    }
    return u;
  }
  return Ignored{op};
}

std::vector<std::byte> message_frame(std::uint32_t subscription_id, std::uint64_t log_time_ns, std::span<const std::byte> data) {
  std::vector<std::byte> out;
  out.reserve(13 + data.size());
  out.push_back(std::byte{0x01});
  put_u32(out, subscription_id);
  put_u64(out, log_time_ns);
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

std::vector<std::byte> time_frame(std::uint64_t time_ns) {
  std::vector<std::byte> out;
  out.push_back(std::byte{0x02});
  put_u64(out, time_ns);
  return out;
}

}  // namespace tecs::bridge
