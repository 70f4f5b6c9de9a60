#pragma once
// Waiting for peers with a deadline, written once: a node before its first tick (the plant for
// its controllers and readers, a controller for its output's reader), replay and verify for the
// unit under test, swap for the plant, the recorder for the command writers.

#include <chrono>
#include <functional>
#include <string>

namespace tecs::nodes {

enum class PeerWait { matched, timed_out, stopped };

//! Polls missing() — what is not matched yet, as " a reader of X ...", empty when all is — every
//! `poll` until it is empty (matched), a stop is asked for (SIGINT/SIGTERM: stopped) or
//! timeout_s has passed (timed_out). each_poll, if given, runs at every poll (a recorder drains
//! meanwhile).
PeerWait wait_for_peers(const std::function<std::string()>& missing, double timeout_s,
                        std::chrono::milliseconds poll = std::chrono::milliseconds(10), const std::function<void()>& each_poll = {});

}  // namespace tecs::nodes
