#include "tecs/bridge/websocket_server.hpp"

#include <map>

#include <utility>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

namespace tecs::bridge {

using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;

struct WebSocketServer::Impl {
  std::string subprotocol;
  Handlers handlers;
  Server server;
  std::map<ClientId, Handle> clients;
  std::map<Handle, ClientId, std::owner_less<Handle>> ids;
  ClientId next_id = 1;
  long tick_period_ms = 10;
  bool stopping = false;

  Server::connection_ptr connection(ClientId client) const {
    const auto it = clients.find(client);
    if (it == clients.end()) return nullptr;
    std::error_code ec;
    auto con = const_cast<Server&>(server).get_con_from_hdl(it->second, ec);
    return ec ? nullptr : con;
  }

  void schedule() {
    server.set_timer(tick_period_ms, [this](const std::error_code& ec) {
      if (ec || stopping) return;
      if (handlers.tick) handlers.tick();
      if (!stopping) schedule();
    });
  }
};

WebSocketServer::WebSocketServer(std::string subprotocol, Handlers handlers) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.subprotocol = std::move(subprotocol);
  m.handlers = std::move(handlers);
  m.server.clear_access_channels(websocketpp::log::alevel::all);
  m.server.clear_error_channels(websocketpp::log::elevel::all);
  m.server.init_asio();
  m.server.set_reuse_addr(true);
  m.server.set_validate_handler([&m](Handle h) {
    const auto con = m.server.get_con_from_hdl(std::move(h));
    for (const auto& p : con->get_requested_subprotocols()) {
      if (p == m.subprotocol) {
        con->select_subprotocol(m.subprotocol);
        return true;
      }
    }
    if (m.handlers.refused) m.handlers.refused(con->get_remote_endpoint());
    return false;
  });
  m.server.set_open_handler([&m](const Handle& h) {
    const ClientId id = m.next_id++;
    m.clients[id] = h;
    m.ids[h] = id;
    if (m.handlers.opened) m.handlers.opened(id, m.server.get_con_from_hdl(h)->get_remote_endpoint());
  });
  m.server.set_close_handler([&m](const Handle& h) {
    const auto it = m.ids.find(h);
    if (it == m.ids.end()) return;
    const ClientId id = it->second;
    m.ids.erase(it);
    m.clients.erase(id);
    if (m.handlers.closed) m.handlers.closed(id);
  });
  m.server.set_fail_handler([&m](const Handle& h) {
    const auto it = m.ids.find(h);
    if (it == m.ids.end()) return;
    m.clients.erase(it->second);
    if (m.handlers.closed) m.handlers.closed(it->second);
    m.ids.erase(it);
  });
  m.server.set_message_handler([&m](const Handle& h, const Server::message_ptr& msg) {
    const auto it = m.ids.find(h);
    if (it == m.ids.end() || msg->get_opcode() != websocketpp::frame::opcode::text) return;
    if (m.handlers.text) m.handlers.text(it->second, msg->get_payload());
  });
}

WebSocketServer::~WebSocketServer() = default;

std::string WebSocketServer::listen(const std::string& address, std::uint16_t port) {
  std::error_code ec;
  const auto ip = asio::ip::make_address(address, ec);
  if (ec) return "address " + address + ": " + ec.message();
  impl_->server.listen(asio::ip::tcp::endpoint(ip, port), ec);
  if (ec) return address + ":" + std::to_string(port) + ": " + ec.message();
  impl_->server.start_accept(ec);
  return ec ? ec.message() : std::string();
}

void WebSocketServer::run(long tick_period_ms) {
  impl_->tick_period_ms = tick_period_ms;
  impl_->schedule();
  impl_->server.run();
}

void WebSocketServer::stop(const std::string& reason) {
  Impl& m = *impl_;
  m.stopping = true;
  std::error_code ignored;
  m.server.stop_listening(ignored);
  for (const auto& [id, h] : m.clients) m.server.close(h, websocketpp::close::status::going_away, reason, ignored);
  m.server.set_timer(500, [&m](const std::error_code&) { m.server.stop(); });
}

bool WebSocketServer::send_text(ClientId client, const std::string& text) {
  const auto it = impl_->clients.find(client);
  if (it == impl_->clients.end()) return false;
  std::error_code ec;
  impl_->server.send(it->second, text, websocketpp::frame::opcode::text, ec);
  return !ec;
}

bool WebSocketServer::send_binary(ClientId client, const void* data, std::size_t size) {
  const auto it = impl_->clients.find(client);
  if (it == impl_->clients.end()) return false;
  std::error_code ec;
  impl_->server.send(it->second, data, size, websocketpp::frame::opcode::binary, ec);
  return !ec;
}

std::size_t WebSocketServer::buffered(ClientId client) const {
  const auto con = impl_->connection(client);
  return con ? con->get_buffered_amount() : 0;
}

void WebSocketServer::close(ClientId client, int code, const std::string& reason) {
  const auto it = impl_->clients.find(client);
  if (it == impl_->clients.end()) return;
  std::error_code ignored;
  impl_->server.close(it->second, static_cast<websocketpp::close::status::value>(code), reason, ignored);
}

}  // namespace tecs::bridge
