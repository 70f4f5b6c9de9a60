// Recording benchmark (issue 6): what a recorder of the full stack writes — 10 topics at
// 1000 Hz for 60 s of sim time, 600,000 CDR-like samples of 100-300 bytes (an encapsulation
// header, the tick, slowly varying doubles) — written to one MCAP file with each chunk
// compression (1 MiB chunks), then read back in log-time order. Reports, median of several
// runs: write MB/s (of message bytes handed to the writer) and messages/s (close included),
// file size and compression ratio, and read messages/s, by wall time and per CPU-second (the
// machine is shared: wall time varies with the load, CPU time much less). One thread; the file
// goes to the page cache (no fsync), as a recorder's does.
//
//   build/bin/recording_bench [RUNS] [FILE]     (default 3 runs, <tmp>/recording_bench.mcap)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <string>
#include <vector>

#include "tecs/recording/mcap_reader.hpp"
#include "tecs/recording/mcap_writer.hpp"

namespace rec = tecs::recording;

namespace {

constexpr int kTopics = 10;
constexpr std::uint64_t kRateHz = 1000;
constexpr std::uint64_t kDurationS = 60;
constexpr std::uint64_t kPeriodNs = 1'000'000'000 / kRateHz;

//! [s] of CPU this process has used: steadier than wall time on a shared machine.
double cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Run {
  double write_s = 0, read_s = 0;          //!< [s] wall
  double write_cpu_s = 0, read_cpu_s = 0;  //!< [s] CPU
  std::uint64_t messages = 0, payload_bytes = 0, file_bytes = 0, read_messages = 0;
};

//! The sample of topic `t` at tick `k`: CDR_LE header, uint64 tick, then doubles of which two
//! move each tick (the rest stay as they were, like most telemetry fields between ticks).
void fill_sample(std::vector<std::byte>& b, int t, std::uint64_t k) {
  const std::size_t doubles = 12 + static_cast<std::size_t>(t) * 3;  // 112 .. 328 bytes
  if (b.empty()) {
    b.assign(4 + 8 + 8 * doubles, std::byte{0});
    b[1] = std::byte{0x01};
    for (std::size_t i = 0; i < doubles; ++i) {
      const double v = 1e3 * static_cast<double>(i + 1) + 0.1 * static_cast<double>(t);
      std::memcpy(b.data() + 12 + 8 * i, &v, 8);
    }
  }
  std::memcpy(b.data() + 4, &k, 8);
  const double x = 1e-3 * static_cast<double>(k);
  const double moving[2] = {std::sin(x), 1e4 + static_cast<double>(k % 997)};
  std::memcpy(b.data() + 12, moving, sizeof moving);
}

Run run_once(const std::filesystem::path& path, rec::Compression c) {
  Run r;
  std::vector<std::vector<std::byte>> samples(kTopics);
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_s();
  {
    rec::WriterOptions o;
    o.compression = c;
    rec::McapWriter w(path, o);
    std::vector<std::uint16_t> ch;
    for (int t = 0; t < kTopics; ++t) {
      const std::string type = "tecs::Topic" + std::to_string(t);
      const auto s = w.add_schema(
          type, "omgidl",
          rec::to_bytes("module tecs { struct Topic" + std::to_string(t) + " { unsigned long long tick; sequence<double> v; }; };"));
      ch.push_back(w.add_channel("tecs/topic_" + std::to_string(t), "cdr", s));
    }
    for (std::uint64_t k = 0; k < kRateHz * kDurationS; ++k) {
      for (int t = 0; t < kTopics; ++t) {
        fill_sample(samples[t], t, k);
        w.write(ch[t], static_cast<std::uint32_t>(k), k * kPeriodNs, k * kPeriodNs, samples[t]);
        ++r.messages;
        r.payload_bytes += samples[t].size();
      }
    }
    w.close();
    r.file_bytes = w.stats().file_bytes;
  }
  const auto t1 = std::chrono::steady_clock::now();
  const double c1 = cpu_s();
  // Making the samples is timed with the writes; main() prints what it costs alone.
  rec::McapReader reader(path);
  std::uint64_t checksum = 0;
  const auto err = reader.for_each_message({}, [&](const rec::MessageView& m) {
    ++r.read_messages;
    checksum += m.data.size();
  });
  const auto t2 = std::chrono::steady_clock::now();
  const double c2 = cpu_s();
  if (err || r.read_messages != r.messages || checksum != r.payload_bytes) {
    std::fprintf(stderr, "recording_bench: read back %llu of %llu messages%s%s\n", static_cast<unsigned long long>(r.read_messages),
                 static_cast<unsigned long long>(r.messages), err ? ": " : "", err ? err->to_string().c_str() : "");
    std::exit(1);
  }
  r.write_s = std::chrono::duration<double>(t1 - t0).count();
  r.read_s = std::chrono::duration<double>(t2 - t1).count();
  r.write_cpu_s = c1 - c0;
  r.read_cpu_s = c2 - c1;
  return r;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  const std::filesystem::path path =
      argc > 2 ? std::filesystem::path(argv[2]) : std::filesystem::temp_directory_path() / "recording_bench.mcap";

  // The cost of making the samples alone, to read the write numbers against.
  {
    std::vector<std::vector<std::byte>> b(kTopics);
    std::uint64_t sum = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::uint64_t k = 0; k < kRateHz * kDurationS; ++k) {
      for (int t = 0; t < kTopics; ++t) {
        fill_sample(b[t], t, k);
        sum += static_cast<std::uint64_t>(b[t][12]);
      }
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("recording_bench: making the 600,000 samples alone takes %.3f s [%llu]\n", s, static_cast<unsigned long long>(sum));
  }

  for (rec::Compression c : {rec::Compression::none, rec::Compression::lz4, rec::Compression::zstd}) {
    const std::string name = c == rec::Compression::none ? "none" : std::string(rec::compression_name(c));
    std::vector<double> wmb, wmsg, rmsg, wmb_cpu, wmsg_cpu, rmsg_cpu;
    Run last;
    for (int i = 0; i < runs; ++i) {
      last = run_once(path, c);
      const auto mb = static_cast<double>(last.payload_bytes) / 1e6;
      const auto n = static_cast<double>(last.messages);
      wmb.push_back(mb / last.write_s);
      wmsg.push_back(n / last.write_s);
      rmsg.push_back(n / last.read_s);
      wmb_cpu.push_back(mb / last.write_cpu_s);
      wmsg_cpu.push_back(n / last.write_cpu_s);
      rmsg_cpu.push_back(n / last.read_cpu_s);
    }
    std::printf(
        "recording_bench: %-4s %llu msgs, %.1f MB of samples -> %.1f MB file (%.2fx), median of %d:\n"
        "  wall: write %.0f MB/s, %.2f M msgs/s; read %.2f M msgs/s\n"
        "  CPU:  write %.0f MB/s, %.2f M msgs/s; read %.2f M msgs/s (per CPU-second)\n",
        name.c_str(), static_cast<unsigned long long>(last.messages), static_cast<double>(last.payload_bytes) / 1e6,
        static_cast<double>(last.file_bytes) / 1e6, static_cast<double>(last.payload_bytes) / static_cast<double>(last.file_bytes), runs,
        median(wmb), median(wmsg) / 1e6, median(rmsg) / 1e6, median(wmb_cpu), median(wmsg_cpu) / 1e6, median(rmsg_cpu) / 1e6);
  }
  std::filesystem::remove(path);
  return 0;
}
