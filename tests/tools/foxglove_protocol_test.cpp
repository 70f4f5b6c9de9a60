// The Foxglove WebSocket protocol's framing (apps/bridge/foxglove_protocol.hpp) against the
// spec (github.com/foxglove/ws-protocol, docs/spec.md): the JSON a server sends, what it reads
// from a client, and the binary frames byte by byte.
#include "tecs/bridge/foxglove_protocol.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace tecs::bridge {
namespace {

TEST(FoxgloveProtocol, ServerInfoOffersTheSimTimeClockAndCdr) {
  const auto j = nlohmann::json::parse(server_info_json("tecs bridge", {{"dds.domain", "7"}}, "s1"));
  EXPECT_EQ(j["op"], "serverInfo");
  EXPECT_EQ(j["name"], "tecs bridge");
  EXPECT_EQ(j["capabilities"], nlohmann::json::array({"time"}));
  EXPECT_EQ(j["supportedEncodings"], nlohmann::json::array({"cdr"}));
  EXPECT_EQ(j["metadata"]["dds.domain"], "7");
  EXPECT_EQ(j["sessionId"], "s1");
}

TEST(FoxgloveProtocol, AdvertiseCarriesTheOmgIdlSchema) {
  const auto j = nlohmann::json::parse(advertise_json({{3, "tecs/SensorFrame", "tecs::msg::SensorFrame", "module tecs {};"}}));
  EXPECT_EQ(j["op"], "advertise");
  ASSERT_EQ(j["channels"].size(), 1u);
  const auto& c = j["channels"][0];
  EXPECT_EQ(c["id"], 3);
  EXPECT_EQ(c["topic"], "tecs/SensorFrame");
  EXPECT_EQ(c["encoding"], "cdr");
  EXPECT_EQ(c["schemaName"], "tecs::msg::SensorFrame");
  EXPECT_EQ(c["schemaEncoding"], "omgidl");
  EXPECT_EQ(c["schema"], "module tecs {};");
}

TEST(FoxgloveProtocol, ReadsSubscribeAndUnsubscribe) {
  const auto s = parse_client_message(R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})");
  ASSERT_TRUE(std::holds_alternative<Subscribe>(s));
  const auto& subs = std::get<Subscribe>(s).subscriptions;
  ASSERT_EQ(subs.size(), 2u);
  EXPECT_EQ(subs[1], (std::pair<std::uint32_t, std::uint32_t>{1, 5}));
  const auto u = parse_client_message(R"({"op":"unsubscribe","subscriptionIds":[1]})");
  ASSERT_TRUE(std::holds_alternative<Unsubscribe>(u));
  EXPECT_EQ(std::get<Unsubscribe>(u).subscription_ids, std::vector<std::uint32_t>{1});
  const auto other = parse_client_message(R"({"op":"advertise","channels":[]})");
  ASSERT_TRUE(std::holds_alternative<Ignored>(other));
  EXPECT_EQ(std::get<Ignored>(other).op, "advertise");
}

TEST(FoxgloveProtocol, RefusesMalformedClientMessagesSayingWhy) {
  auto what = [](const std::string& text) {
    try {
      parse_client_message(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(what("[1,2]"), "not a JSON object");
  EXPECT_EQ(what(R"({"subscriptions":[]})"), "no \"op\"");
  EXPECT_EQ(what(R"({"op":"subscribe"})"), "subscribe: no \"subscriptions\" array");
  EXPECT_EQ(what(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":2}]})"), "subscribe: \"id\" must be a non-negative integer");
}

TEST(FoxgloveProtocol, BinaryFramesAreLittleEndianAsTheSpecLaysThemOut) {
  const std::vector<std::byte> data = {std::byte{0x00}, std::byte{0x01}, std::byte{0xAA}};
  const auto m = message_frame(0x04030201u, 0x0807060504030201ull, data);
  ASSERT_EQ(m.size(), 1u + 4u + 8u + 3u);
  EXPECT_EQ(m[0], std::byte{0x01});
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m[1 + i], std::byte(i + 1)) << i;
  for (int i = 0; i < 8; ++i) EXPECT_EQ(m[5 + i], std::byte(i + 1)) << i;
  EXPECT_EQ(m[13], std::byte{0x00});
  EXPECT_EQ(m[15], std::byte{0xAA});
  const auto t = time_frame(1'000'000'000ull);
  ASSERT_EQ(t.size(), 9u);
  EXPECT_EQ(t[0], std::byte{0x02});
  std::uint64_t back = 0;
  for (int i = 0; i < 8; ++i) back |= static_cast<std::uint64_t>(t[1 + i]) << (8 * i);
  EXPECT_EQ(back, 1'000'000'000ull);
}

}  // namespace
}  // namespace tecs::bridge
