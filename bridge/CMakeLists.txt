# tecs::bridge — the live view: the Foxglove WebSocket protocol (foxglove_protocol.*, no sockets, no DDS), a
# WebSocket server (websocket_server.*: websocketpp on standalone asio, Debian's
# libwebsocketpp-dev and libasio-dev; C++17, which websocketpp 0.8 needs) and the bridge that
# streams a run's topics through them (bridge_server.*). `tecs bridge` and `tecs launch --live`.
find_path(WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_path(ASIO_INCLUDE_DIR asio.hpp REQUIRED)
add_library(tecs_foxglove_protocol STATIC src/foxglove_protocol.cpp)
target_include_directories(tecs_foxglove_protocol PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_foxglove_protocol PRIVATE nlohmann_json::nlohmann_json)

add_library(tecs_websocket_server STATIC src/websocket_server.cpp)
set_target_properties(tecs_websocket_server PROPERTIES CXX_STANDARD 17)
target_include_directories(tecs_websocket_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include PRIVATE ${WEBSOCKETPP_INCLUDE_DIR} ${ASIO_INCLUDE_DIR})
target_compile_definitions(tecs_websocket_server PRIVATE ASIO_STANDALONE _WEBSOCKETPP_CPP11_STL_)
find_package(Threads REQUIRED)
target_link_libraries(tecs_websocket_server PRIVATE Threads::Threads)

add_library(tecs_bridge STATIC src/bridge_server.cpp)
add_library(tecs::bridge ALIAS tecs_bridge)
target_include_directories(tecs_bridge PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(tecs_bridge PUBLIC tecs::nodes tecs_foxglove_protocol PRIVATE tecs_websocket_server tecs::dds tecs::cdr tecs::exec)
