#include "tecs/bridge/bridge_server.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <optional>

#include "tecs/bridge/foxglove_protocol.hpp"
#include "tecs/bridge/websocket_server.hpp"
#include "tecs/cdr/cdr_decoder.hpp"
#include "tecs/core/run_result.hpp"
#include "tecs/dds/raw_endpoints.hpp"
#include "tecs/dds/topic_registry.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/say.hpp"
#include "tecs/exec/stop_signal.hpp"

namespace tecs::bridge {

namespace {

using ClientId = WebSocketServer::ClientId;
using Clock = std::chrono::steady_clock;
constexpr long kDrainPeriodMs = 10;

struct Client {
  std::map<std::uint32_t, std::uint32_t> subscriptions;  // subscription id -> channel id
  std::map<std::uint32_t, Clock::time_point> last_sent;  // channel id -> when its last message was sent (wall)
  std::uint64_t sent = 0, dropped = 0;
  std::optional<Clock::time_point> behind_since;  // its backlog above the limit since
  bool closing = false;                           // closed for being too slow
  std::string name;
};

struct Channel {
  ChannelInfo info;
  dds::TopicInfo topic;
  std::unique_ptr<dds::RawReader> reader;  // opened on the first subscription
  bool has_final = false;
};

class Bridge {
 public:
  explicit Bridge(const BridgeOptions& opt)
      : opt_(opt),
        domain_(nodes::join_run(opt.dds)),
        server_(kSubprotocol, {.opened = [this](ClientId id, const std::string& remote) { open(id, remote); },
                               .closed = [this](ClientId id) { close(id); },
                               .text = [this](ClientId id, const std::string& text) { message(id, text); },
                               .refused =
                                   [](const std::string& remote) {
                                     exec::log::warn("refused a client from {}: it does not offer the {} subprotocol", remote,
                                                     kSubprotocol);
                                   },
                               .tick = [this] { tick(); }}),
        start_(Clock::now()) {
    open_channels();
  }

  static constexpr const char* kNoWriter = "no writer";

  int run() {
    if (const std::string error = server_.listen(opt_.address, opt_.port); !error.empty()) {
      exec::log::error("cannot listen on {}", error);
      return 1;
    }
    const std::string serving =
        fmt::format("serving {} channels of DDS domain {}, partition {} on ws://{}:{} (Foxglove WebSocket protocol)", channels_.size(),
                    opt_.dds.domain, opt_.dds.partition, opt_.address, opt_.port);
    exec::say("tecs bridge: {}; waiting up to {} s (--idle-timeout) for the run's first sample", serving, opt_.idle_timeout_s);
    exec::log::info("{}", serving);  // in the node's log too (tecs launch --live: OUT/logs/bridge.log)
    server_.run(kDrainPeriodMs);
    for (const auto& [id, c] : clients_) report(c);
    if (ended_by_ == kNoWriter) {
      exec::say("tecs bridge: no TECS writer on DDS domain {}, partition {} within {} s: nothing served", opt_.dds.domain,
                opt_.dds.partition, opt_.idle_timeout_s);
      return core::exit_code(core::ExitStatus::bad_input);
    }
    exec::say("tecs bridge: {}; {} clients served", ended_by_, served_);
    return core::exit_code(exec::stop_requested() ? core::ExitStatus::stopped : core::ExitStatus::success);
  }

 private:
  void open_channels() {
    const cdr::IdlSchema schema = cdr::IdlSchema::parse(dds::idl_text(), "tecs.idl");
    std::uint32_t id = 1;
    for (const auto& t : dds::all_topics()) {
      if (!opt_.topics.empty() && std::find(opt_.topics.begin(), opt_.topics.end(), t.name) == opt_.topics.end()) continue;
      Channel c;
      c.info = {id++, t.name, t.type_name, dds::idl_text()};
      c.topic = t;
      if (const cdr::StructDef* s = schema.find_struct(t.type_name)) {
        c.has_final = std::any_of(s->members.begin(), s->members.end(), [](const cdr::Member& m) { return m.name == "final_tick"; });
      }
      // Read from DDS only once a client subscribes (no packet for a topic nobody watches), but
      // the run's end always (it stops the bridge).
      if (c.has_final) {
        final_decoder_ = std::make_unique<cdr::CdrDecoder>(schema, t.type_name);
        c.reader = std::make_unique<dds::RawReader>(domain_, t, dds::RawHistory::keep_all);
      }
      channels_.push_back(std::move(c));
    }
    for (const auto& n : opt_.topics) {
      if (std::none_of(channels_.begin(), channels_.end(), [&](const Channel& c) { return c.info.topic == n; })) {
        throw std::invalid_argument("--topics " + n + ": not a TECS topic");
      }
    }
  }

  void open(ClientId id, const std::string& remote) {
    Client& c = clients_[id];
    c.name = remote;
    std::vector<ChannelInfo> infos;
    for (const auto& ch : channels_) infos.push_back(ch.info);
    server_.send_text(
        id, server_info_json("tecs bridge", {{"dds.domain", std::to_string(opt_.dds.domain)}, {"dds.partition", opt_.dds.partition}},
                             opt_.dds.partition));
    server_.send_text(id, advertise_json(infos));
    exec::log::info("client {} connected", c.name);
    ++served_;
  }

  void close(ClientId id) {
    const auto it = clients_.find(id);
    if (it == clients_.end()) return;
    report(it->second);
    clients_.erase(it);
  }

  void report(const Client& c) const {
    if (c.dropped > 0) {
      exec::log::warn("client {}: {} messages sent, {} dropped (it read slower than the run wrote)", c.name, c.sent, c.dropped);
    } else {
      exec::log::info("client {}: {} messages sent, none dropped", c.name, c.sent);
    }
  }

  void message(ClientId id, const std::string& text) {
    auto it = clients_.find(id);
    if (it == clients_.end()) return;
    try {
      const ClientMessage msg = parse_client_message(text);
      if (const auto* s = std::get_if<Subscribe>(&msg)) {
        for (const auto& [sub, channel] : s->subscriptions) {
          if (channel == 0 || channel > channels_.size()) {
            server_.send_text(id, status_json(1, "subscribe: no channel " + std::to_string(channel)));
            continue;
          }
          it->second.subscriptions[sub] = channel;
          open_reader(channels_[channel - 1]);
          for (auto& clock : channels_) {
            if (clock.info.topic == "tecs/SensorFrame") open_reader(clock);  // the sim-time clock
          }
        }
      } else if (const auto* u = std::get_if<Unsubscribe>(&msg)) {
        for (auto sub : u->subscription_ids) it->second.subscriptions.erase(sub);
      } else {
        server_.send_text(id, status_json(1, std::get<Ignored>(msg).op + ": not offered by this server"));
      }
    } catch (const std::invalid_argument& e) {
      server_.send_text(id, status_json(2, std::string("a message this server cannot read: ") + e.what()));
    }
  }

  void open_reader(Channel& ch) {
    if (!ch.reader) ch.reader = std::make_unique<dds::RawReader>(domain_, ch.topic, dds::RawHistory::keep_all);
  }

  // Whether a client can take one more message now: its socket's backlog under the limit. One
  // that stays above it for slow_client_s is closed.
  bool can_take(ClientId id, Client& c, Clock::time_point now) {
    if (c.closing) return false;
    if (server_.buffered(id) <= opt_.max_buffered_bytes) {
      c.behind_since.reset();
      return true;
    }
    if (!c.behind_since) c.behind_since = now;
    if (now - *c.behind_since > std::chrono::duration<double>(opt_.slow_client_s)) {
      exec::log::warn("client {}: more than {} bytes waiting for {} s: closing it ({} messages dropped)", c.name, opt_.max_buffered_bytes,
                      opt_.slow_client_s, c.dropped);
      c.closing = true;
      server_.close(id, 1008, "too slow: messages were dropped");
    }
    return false;
  }

  void forward(const Channel& ch, std::span<const std::byte> bytes, Clock::time_point now) {
    heard_ = true;
    const cdr::StampValue stamp = cdr::read_stamp(bytes);
    const std::uint64_t log_ns = stamp.time_ns > 0 ? static_cast<std::uint64_t>(stamp.time_ns) : 0;
    if (ch.info.topic == "tecs/SensorFrame" && stamp.time_ns > sim_time_ns_) {
      sim_time_ns_ = stamp.time_ns;
      exec::log::set_sim_time(stamp.tick, stamp.time_ns);
    }
    if (ch.has_final && final_decoder_) {
      std::vector<cdr::Field> fields;
      final_decoder_->decode(bytes, fields);
      for (const auto& f : fields) {
        if (f.path == "final_tick" && f.value.b && !final_at_) final_at_ = now;
      }
    }
    const auto min_gap = std::chrono::duration<double>(opt_.max_rate_hz > 0 ? 1.0 / opt_.max_rate_hz : 0.0);
    for (auto& [id, c] : clients_) {
      for (const auto& [sub, channel] : c.subscriptions) {
        if (channel != ch.info.id) continue;
        const auto last = c.last_sent.find(channel);
        if (opt_.max_rate_hz > 0 && last != c.last_sent.end() && now - last->second < min_gap) continue;  // decimated
        if (!can_take(id, c, now)) {
          ++c.dropped;
          continue;
        }
        const auto frame = message_frame(sub, log_ns, bytes);
        if (server_.send_binary(id, frame.data(), frame.size())) {
          ++c.sent;
          c.last_sent[channel] = now;
        }
      }
    }
  }

  void drain() {
    const auto now = Clock::now();
    const std::int64_t before = sim_time_ns_;
    for (auto& ch : channels_) {
      if (ch.reader) ch.reader->take([&](std::span<const std::byte> b, const dds_sample_info_t&) { forward(ch, b, now); });
    }
    if (sim_time_ns_ > before) {
      const auto frame = time_frame(static_cast<std::uint64_t>(sim_time_ns_));
      for (auto& [id, c] : clients_) {
        if (can_take(id, c, now)) server_.send_binary(id, frame.data(), frame.size());
      }
    }
  }

  // Why the bridge stops now; empty while it serves on.
  std::string done(Clock::time_point now) const {
    if (exec::stop_requested()) return "stopped by a signal";
    if (opt_.duration_s > 0 && now - start_ > std::chrono::duration<double>(opt_.duration_s)) return "--duration reached";
    if (!heard_ && now - start_ > std::chrono::duration<double>(opt_.idle_timeout_s)) return kNoWriter;
    return opt_.stop_on_final_tick && final_at_ && now - *final_at_ > std::chrono::seconds(1) ? "the run ended" : "";
  }

  void tick() {
    drain();
    if (stopping_) return;
    ended_by_ = done(Clock::now());
    if (ended_by_.empty()) return;
    stopping_ = true;
    exec::log::info("{}: closing {} clients", ended_by_, clients_.size());
    server_.stop(ended_by_);
  }

  BridgeOptions opt_;
  dds::Domain domain_;
  WebSocketServer server_;
  std::vector<Channel> channels_;
  std::unique_ptr<cdr::CdrDecoder> final_decoder_;
  std::map<ClientId, Client> clients_;
  bool stopping_ = false;
  bool heard_ = false;      //!< a sample of the run has come in
  std::string ended_by_;    //!< why it stopped
  std::size_t served_ = 0;  //!< clients that connected
  std::int64_t sim_time_ns_ = -1;
  std::optional<Clock::time_point> final_at_;
  Clock::time_point start_;
};

}  // namespace

int run_bridge(const BridgeOptions& options) {
  const exec::StopOnSignal stop_on_signal;
  Bridge bridge(options);
  return bridge.run();
}

}  // namespace tecs::bridge
