#include "tecs/nodes/plant_recording.hpp"

#include <chrono>
#include <set>

#include <pthread.h>
#include <sys/resource.h>
#include <unistd.h>

#include "tecs/dds/topic_registry.hpp"
#include "tecs/exec/cpu_placement.hpp"
#include "tecs/exec/log.hpp"
#include "tecs/exec/stop_signal.hpp"

namespace tecs::nodes {

namespace {
constexpr int kRecordingNice = 19;  // the lowest priority SCHED_OTHER has
}  // namespace

PlantRecording::PlantRecording(const dds::Domain& domain, const PlantRecordingOptions& options)
    : session_(domain, options.file, options.choice), cpus_(options.cpus) {
  session_.open_readers(false);
  session_.open_readers(true);
  for (const auto& t : dds::all_topics()) {
    if (t.profile == dds::QosProfile::telemetry) own_topics_.push_back(t.name);
  }
}

PlantRecording::~PlantRecording() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void PlantRecording::start() {
  thread_ = std::thread([this] { run(); });
}

void PlantRecording::run() {
  pthread_setname_np(pthread_self(), "tecs-recording");
  // This thread only: the plant's ticks keep their priority and CPUs.
  if (setpriority(PRIO_PROCESS, static_cast<id_t>(gettid()), kRecordingNice) != 0) {
    exec::log::warn("recording: cannot lower the recording thread's priority (nice {})", kRecordingNice);
  }
  try {
    exec::run_this_thread_on_cpus(cpus_, "--record-cpus");
  } catch (const std::exception& e) {
    exec::log::warn("recording: {}; the recording thread stays on the plant's CPUs", e.what());
  }
  RecordingPump pump(session_);
  try {
    while (!stop_.load(std::memory_order_acquire)) pump.beat();
  } catch (const std::exception& e) {
    // A full disk (or any write that fails) is an expected end, not a crash: the run stops at
    // the next tick boundary and the file is closed valid at its last whole chunk.
    failure_ = e.what();
    session_.close_after_failure();  // frees the failed chunk's bytes for the run's last rows and reports
    failed_.store(true, std::memory_order_release);
    exec::log::error("recording: {}: ending the run at the next tick boundary", failure_);
    exec::request_stop();
  }
}

std::optional<std::string> PlantRecording::failure() const {
  if (!failed_.load(std::memory_order_acquire)) return std::nullopt;
  return failure_;
}

RecordingResult PlantRecording::finish(double linger_s, double wall_s) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(linger_s));
  const std::set<std::string> own(own_topics_.begin(), own_topics_.end());
  // The thread drains meanwhile; the session's state is read here only through DDS's counts.
  while (std::chrono::steady_clock::now() < deadline && session_.writers_left(own))
    std::this_thread::sleep_for(RecordingPump::kDrainPeriod);
  if (session_.writers_left(own)) exec::log::warn("recording: writers still matched {} s after the final tick; stopping", linger_s);
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  if (!failure()) session_.drain();
  return session_.finish(failure()               ? "a write that failed: " + *failure()
                         : session_.final_seen() ? "the final tick"
                                                 : "the end of the run",
                         wall_s, "");
}

}  // namespace tecs::nodes
