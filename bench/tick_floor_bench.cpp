// The floor under a lockstep tick (issue: DDS stack; the node contract): the tick's message
// pattern with no DDS and no physics. Three processes, as in `tecs launch --pin`: a "plant"
// sends each tick's frame (a 520-byte datagram, the size of a tecs/SensorFrame) to a "reel
// controller" and then to a "crawler"; the crawler answers the reel controller with the
// guidance of the next tick (64 bytes); the reel controller, once it has tick k's frame and
// guidance (none for tick 0), answers the plant with tick k's command (64 bytes), which the
// plant waits for before the next tick. Plain blocking UDP on 127.0.0.1 (loopback only). The
// plant runs on the last CPU, the reel controller and the crawler on the one before, the
// crawler under SCHED_BATCH (--unpinned: wherever the OS puts them, every one SCHED_OTHER).
//
// What the kernel and the machine charge for four datagrams and their wake-ups a tick is what
// any implementation of the stack pays; the stack's per-tick cost minus this floor is what DDS
// and our own code add (docs/dds.md, speed). Every wait is bounded (5 s), every process is
// stopped by its pid, and a missing or wrong datagram ends the run with a message.
//
//   build/bin/tick_floor_bench [TICKS] [RUNS] [--unpinned]
//   prints the median, min and max microseconds per tick over RUNS runs of TICKS ticks.
#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "tecs/exec/clock.hpp"
#include "tecs/exec/cpu_placement.hpp"
#include "tecs/exec/real_time_priority.hpp"

namespace {

constexpr std::size_t kTickBytes = 520;   // a tecs/SensorFrame of the paper's 4 bodies, 3 segments
constexpr std::size_t kAnswerBytes = 64;  // a command or a guidance sample, about
constexpr std::int64_t kStop = -1;        // the tick number that ends a run

using tecs::exec::monotonic_ns;

// Ends the run with what failed (and the system's reason, for a failed call).
[[noreturn]] void fail(const std::string& what, bool system_call = true) {
  if (system_call)
    std::fprintf(stderr, "tick_floor_bench: %s: %s\n", what.c_str(), std::strerror(errno));
  else
    std::fprintf(stderr, "tick_floor_bench: %s\n", what.c_str());
  std::exit(1);
}

struct Endpoint {
  int fd = -1;
  sockaddr_in address{};
};

// A UDP socket bound to 127.0.0.1 on a free port, receives time out after 5 s.
Endpoint loopback_socket() {
  Endpoint e;
  e.fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (e.fd < 0) fail("socket");
  e.address.sin_family = AF_INET;
  e.address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (bind(e.fd, reinterpret_cast<sockaddr*>(&e.address), sizeof e.address) != 0) fail("bind 127.0.0.1");
  socklen_t length = sizeof e.address;
  if (getsockname(e.fd, reinterpret_cast<sockaddr*>(&e.address), &length) != 0) fail("getsockname");
  timeval timeout{5, 0};
  if (setsockopt(e.fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout) != 0) fail("SO_RCVTIMEO");
  return e;
}

// This process on one CPU, as the nodes' --cpus does it.
void pin_to(int cpu) {
  try {
    tecs::exec::run_on_cpus({cpu}, "pinning");
  } catch (const std::exception& e) {
    fail(e.what(), false);
  }
}

// What a datagram is: the tick it is stamped with, and from whom.
enum class Kind : std::int64_t { frame = 1, guidance = 2, command = 3 };
struct Datagram {
  std::int64_t tick = 0;
  Kind kind = Kind::frame;
};

// This process under SCHED_BATCH, as the crawler's --sched-batch does it.
void in_background() {
  try {
    tecs::exec::run_in_background(true, "SCHED_BATCH");
  } catch (const std::exception& e) {
    fail(e.what(), false);
  }
}

void send_tick(const Endpoint& from, const Endpoint& to, Datagram d, std::size_t bytes) {
  char buffer[kTickBytes] = {};
  std::memcpy(buffer, &d, sizeof d);
  if (sendto(from.fd, buffer, bytes, 0, reinterpret_cast<const sockaddr*>(&to.address), sizeof to.address) != static_cast<ssize_t>(bytes))
    fail("sendto");
}

Datagram receive_tick(const Endpoint& at, const char* who) {
  char buffer[kTickBytes];
  const ssize_t n = recv(at.fd, buffer, sizeof buffer, 0);
  if (n < 0) fail(std::string(who) + ": no datagram within 5 s");
  if (n < static_cast<ssize_t>(sizeof(Datagram))) fail(std::string(who) + ": a datagram too short", false);
  Datagram d;
  std::memcpy(&d, buffer, sizeof d);
  return d;
}

// The crawler: each frame in, the next tick's guidance out to the reel controller.
[[noreturn]] void plan_ticks(const Endpoint& self, const Endpoint& reel) {
  for (;;) {
    const Datagram frame = receive_tick(self, "crawler");
    if (frame.tick == kStop) std::exit(0);
    send_tick(self, reel, {frame.tick + 1, Kind::guidance}, kAnswerBytes);
  }
}

// The reel controller: tick k's command once tick k's frame and guidance are in (tick 0 needs
// no guidance), as tecs-reel-controller's lockstep cycle.
[[noreturn]] void control_ticks(const Endpoint& self, const Endpoint& plant) {
  std::int64_t next = 0, framed = -1, guided = 0;
  for (;;) {
    const Datagram d = receive_tick(self, "reel controller");
    if (d.tick == kStop) std::exit(0);
    if (d.kind == Kind::guidance)
      guided = std::max(guided, d.tick);
    else
      framed = d.tick;
    if (framed == next && guided >= next) send_tick(self, plant, {next++, Kind::command}, kAnswerBytes);
  }
}

// One run of `ticks` ticks; returns microseconds per tick.
double run(std::int64_t ticks, bool pinned) {
  // As tecs launch --pin: the last CPU this process may use, and the one before it.
  const std::vector<int> cpus = tecs::exec::available_cpus();
  const int last_cpu = cpus.back();
  const int other_cpu = cpus.size() > 1 ? cpus[cpus.size() - 2] : last_cpu;
  const Endpoint plant = loopback_socket(), reel = loopback_socket(), crawler = loopback_socket();
  const pid_t reel_pid = fork();
  if (reel_pid < 0) fail("fork");
  if (reel_pid == 0) {
    if (pinned) pin_to(other_cpu);
    control_ticks(reel, plant);
  }
  const pid_t crawler_pid = fork();
  if (crawler_pid < 0) fail("fork");
  if (crawler_pid == 0) {
    if (pinned) {
      pin_to(other_cpu);
      in_background();
    }
    plan_ticks(crawler, reel);
  }
  if (pinned) pin_to(last_cpu);
  const std::int64_t start = monotonic_ns();
  for (std::int64_t k = 0; k < ticks; ++k) {
    send_tick(plant, reel, {k, Kind::frame}, kTickBytes);
    send_tick(plant, crawler, {k, Kind::frame}, kTickBytes);
    const Datagram answer = receive_tick(plant, "plant");
    if (answer.tick != k || answer.kind != Kind::command) {
      kill(reel_pid, SIGKILL);
      kill(crawler_pid, SIGKILL);
      fail("plant: a datagram for tick " + std::to_string(answer.tick) + " while waiting for tick " + std::to_string(k) + "'s command",
           false);
    }
  }
  const std::int64_t end = monotonic_ns();
  send_tick(plant, reel, {kStop, Kind::frame}, kTickBytes);
  send_tick(plant, crawler, {kStop, Kind::frame}, kTickBytes);
  for (const pid_t pid : {reel_pid, crawler_pid}) {
    int status = 0;
    if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) fail("an answering node failed", false);
  }
  for (const Endpoint& e : {plant, reel, crawler}) close(e.fd);
  return static_cast<double>(end - start) * 1e-3 / static_cast<double>(ticks);
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t ticks = 200'000;
  int runs = 3;
  bool pinned = true;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--unpinned")
      pinned = false;
    else
      positional.push_back(a);
  }
  try {
    if (!positional.empty()) ticks = std::stoll(positional[0]);
    if (positional.size() > 1) runs = std::stoi(positional[1]);
  } catch (const std::exception&) {
    std::fprintf(stderr, "usage: tick_floor_bench [TICKS] [RUNS] [--unpinned]\n");
    return 2;
  }
  if (ticks < 1 || runs < 1 || positional.size() > 2) {
    std::fprintf(stderr, "usage: tick_floor_bench [TICKS] [RUNS] [--unpinned] (TICKS, RUNS >= 1)\n");
    return 2;
  }
  std::vector<double> us;
  for (int r = 0; r < runs; ++r) us.push_back(run(ticks, pinned));
  std::sort(us.begin(), us.end());
  const double median = us.size() % 2 ? us[us.size() / 2] : (us[us.size() / 2 - 1] + us[us.size() / 2]) / 2;
  std::printf("tick_floor_bench: %lld ticks x %d runs, %s: median %.1f us per tick (min %.1f, max %.1f)\n", static_cast<long long>(ticks),
              runs, pinned ? "pinned as tecs launch --pin" : "unpinned", median, us.front(), us.back());
  return 0;
}
