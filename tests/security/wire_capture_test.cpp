// What goes over the wire under DDS Security is encrypted. The same short crawl runs twice in a
// network namespace the test makes (`unshare --net`: a loopback of its own, nothing else),
// with tcpdump capturing every packet on it: without security, the capture holds the
// telemetry in the clear (bytes of recorded tecs/SensorFrame samples, the scenario's text on
// tecs/Scenario); with it, none of them.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "keystore_fixture.hpp"
#include "process_helpers.hpp"
#include "tecs/recording/mcap_reader.hpp"

namespace tecs::testing {
namespace {

const std::string kTecs = (bin_dir() / "tecs").string();

// The run in a network namespace of its own, captured by tcpdump from before the first packet
// to after the last (tcpdump stopped by its pid). The script is written next to the capture.
int captured_run(const fs::path& scenario, const fs::path& out, const fs::path& capture, const std::string& extra, const fs::path& log) {
  const fs::path script = capture.string() + ".sh";
  std::ofstream(script) << "set -e\n"
                           "ip link set lo up\n"
                           "tcpdump -i lo -U -s 0 -Z root -w '"
                        << capture.string() << "' udp 2> '" << capture.string()
                        << ".log' &\n"
                           "tp=$!\n"
                           "for i in $(seq 100); do grep -q 'listening on' '"
                        << capture.string()
                        << ".log' && break; sleep 0.05; done\n"
                           "status=0\n"
                        << kTecs << " launch '" << scenario.string() << "' --out '" << out.string() << "' " << extra
                        << " || status=$?\n"
                           "sleep 0.2\n"
                           "kill $tp\n"
                           "wait $tp || true\n"
                           "exit $status\n";
  return run_logged("unshare --net sh " + script.string(), log, 180);
}

// Windows of 24 bytes from the payloads of recorded samples of a topic, one from every 100th
// sample: past the encapsulation header (4 bytes) and the stamp (tick and time, 16 bytes), the
// sample's values. A window of few distinct bytes (zeros, padding) is not taken: it could turn
// up anywhere.
std::vector<std::string> payload_windows(const fs::path& mcap, const std::string& topic) {
  constexpr std::size_t kOffset = 20;
  constexpr std::size_t kSize = 24;
  recording::McapReader reader(mcap);
  std::vector<std::string> windows;
  std::size_t n = 0;
  recording::MessageFilter only;
  only.topics = {topic};
  reader.for_each_message(only, [&](const recording::MessageView& m) {
    if (n++ % 100 != 0 || m.data.size() < kOffset + kSize) return;
    std::string w(reinterpret_cast<const char*>(m.data.data()) + kOffset, kSize);
    if (std::set<char>(w.begin(), w.end()).size() >= 10) windows.push_back(std::move(w));
  });
  return windows;
}

std::size_t found(const std::string& haystack, const std::vector<std::string>& needles) {
  return static_cast<std::size_t>(
      std::count_if(needles.begin(), needles.end(), [&](const std::string& n) { return haystack.find(n) != std::string::npos; }));
}

TEST(WireCapture, SecureTrafficHoldsNoTelemetryInTheClearWhileInsecureTrafficDoes) {
  if (std::system("unshare --net true 2> /dev/null") != 0) GTEST_SKIP() << "cannot make a network namespace here (needs root)";
  const fs::path dir = fresh_dir("wire_capture");
  const fs::path scenario = scenario_copy(dir, "crawl_1km_to_5km.yaml", 1100.0);
  const security::KeystoreLayout keys = fresh_keystore("wire_capture_keys");
  ASSERT_EQ(captured_run(scenario, dir / "insecure", dir / "insecure.pcap", "", dir / "insecure.log"), 0)
      << read_text(dir / "insecure.log");
  ASSERT_EQ(captured_run(scenario, dir / "secure", dir / "secure.pcap", "--secure " + keys.dir.string(), dir / "secure.log"), 0)
      << read_text(dir / "secure.log");
  ASSERT_EQ(read_text(dir / "insecure" / "timeseries.csv"), read_text(dir / "secure" / "timeseries.csv"));

  const std::string insecure = read_text(dir / "insecure.pcap");
  const std::string secure = read_text(dir / "secure.pcap");
  ASSERT_GT(secure.size(), 100000u) << "the secure capture is nearly empty: " << read_text(dir / "secure.pcap.log");
  // Each way over the wire: the plant's sensors, the planner's guidance, the controller's commands.
  for (const std::string topic : {"tecs/SensorFrame", "tecs/Guidance", "tecs/ActuatorCommand"}) {
    const std::vector<std::string> windows = payload_windows(dir / "insecure" / "recording.mcap", topic);
    ASSERT_GE(windows.size(), 5u) << topic;
    EXPECT_EQ(payload_windows(dir / "secure" / "recording.mcap", topic), windows) << "the two runs' " << topic << " differ";
    EXPECT_GE(found(insecure, windows), windows.size() * 9 / 10) << topic << " is not in the insecure capture (is the capture working?)";
    EXPECT_EQ(found(secure, windows), 0u) << topic << " in the clear under DDS Security";
  }
}

}  // namespace
}  // namespace tecs::testing
