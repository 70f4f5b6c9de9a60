#pragma once
// A WebSocket server with one subprotocol, behind a small interface: websocketpp on standalone
// asio, one thread (run() until stop()), clients named by number. Its own C++17 translation
// unit: websocketpp 0.8 does not compile as C++20 (template-ids as constructor names), so this
// header keeps to types both standards share.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace tecs::bridge {

class WebSocketServer {
 public:
  using ClientId = std::uint64_t;
  struct Handlers {
    std::function<void(ClientId, const std::string& remote)> opened;
    std::function<void(ClientId)> closed;
    std::function<void(ClientId, const std::string& text)> text;
    std::function<void(const std::string& remote)> refused;  //!< a client without the subprotocol
    std::function<void()> tick;                              //!< every tick period, on the server's thread
  };

  WebSocketServer(std::string subprotocol, Handlers handlers);
  ~WebSocketServer();
  WebSocketServer(const WebSocketServer&) = delete;
  WebSocketServer& operator=(const WebSocketServer&) = delete;

  //! Listens; returns "" or what went wrong (the port taken, a bad address).
  std::string listen(const std::string& address, std::uint16_t port);
  //! Serves on this thread, calling tick every tick_period_ms, until stop().
  void run(long tick_period_ms);
  //! Stops listening, closes every client ("going away", `reason`), and ends run() shortly after.
  void stop(const std::string& reason);

  bool send_text(ClientId client, const std::string& text);
  bool send_binary(ClientId client, const void* data, std::size_t size);
  //! Bytes waiting to be sent to the client (its backlog).
  std::size_t buffered(ClientId client) const;
  //! Closes one client with a WebSocket close code (1008: policy violation) and a reason.
  void close(ClientId client, int code, const std::string& reason);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tecs::bridge
