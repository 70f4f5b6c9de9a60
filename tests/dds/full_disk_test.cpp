// A full disk is an expected condition, not a crash: the plant stops the run at a tick boundary,
// says which file and tick, leaves every file it wrote valid (recording.mcap cut at its last
// whole chunk and ended with a footer, timeseries.csv at its last whole row, the JSON files
// whole, nothing half-written beside them) and exits with the lost-data status (3); the
// launcher says so in its last line. Two ways to fill it: a 20 MB tmpfs the test mounts
// (root), and a file-size limit (`ulimit -f`, any user).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <utility>

#include <sys/mount.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "process_helpers.hpp"

namespace tecs::testing {
namespace {

const std::string kTecs = (bin_dir() / "tecs").string();
const std::string kCrawl = (source_dir() / "scenarios/crawl_1km_to_5km.yaml").string();

nlohmann::json read_json(const fs::path& p) { return nlohmann::json::parse(read_text(p)); }

// Every file of the run folder valid after the disk filled up.
// reason: the system's word for the failed write.
void expect_every_file_valid(const fs::path& stack, const std::string& out, const fs::path& scratch, const std::string& reason) {
  ASSERT_NE(out.rfind("tecs launch: crawl_1km_to_5km: "), std::string::npos) << out;
  const std::string last = out.substr(out.rfind("tecs launch: crawl_1km_to_5km: "));
  EXPECT_NE(last.find("ran, but lost data: "), std::string::npos) << last;
  EXPECT_TRUE(last.find(reason) != std::string::npos) << "the file and the system's reason: " << last;
  const std::string status = read_json(stack / "summary.json")["status"].get<std::string>();
  EXPECT_EQ(status.rfind("failed: ", 0), 0u) << status;
  EXPECT_NE(status.find(reason), std::string::npos) << status;
  EXPECT_NE(status.find("(the run stopped at tick "), std::string::npos) << status;
  EXPECT_NO_THROW(read_json(stack / "recording.json"));
  EXPECT_NO_THROW(read_json(stack / "launch.json"));
  EXPECT_NO_THROW(read_json(stack / "rate_group.json"));
  const std::string csv = read_text(stack / "timeseries.csv");
  ASSERT_FALSE(csv.empty());
  EXPECT_EQ(csv.back(), '\n') << "the last row is cut";
  const std::string header = csv.substr(0, csv.find('\n'));
  const std::string last_row = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(last_row.begin(), last_row.end(), ',')) << last_row;
  const std::string mcap = read_text(stack / "recording.mcap");
  EXPECT_EQ(mcap.substr(mcap.size() - 8), std::string("\x89MCAP0\r\n", 8)) << "the recording ends with the magic";
  const fs::path exported = scratch / "exported";  // not on the full disk
  ASSERT_EQ(run_logged(kTecs + " export " + (stack / "recording.mcap").string() + " --csv " + exported.string(), scratch / "export.log"), 0)
      << read_text(scratch / "export.log");
  EXPECT_EQ(read_text(scratch / "export.log").find("incomplete"), std::string::npos) << "a valid MCAP file, not a salvage";
  for (const auto& e : fs::recursive_directory_iterator(stack)) {
    EXPECT_NE(e.path().extension(), ".new") << e.path() << ": half-written";
    EXPECT_NE(e.path().filename(), ".tecs-reserve") << "the room kept for the last files is given back";
  }
}

// A tmpfs mounted for the test's life, unmounted whatever happens.
struct SmallDisk {
  explicit SmallDisk(fs::path at) : path(std::move(at)) {
    fs::create_directories(path);
    mounted = mount("tmpfs", path.c_str(), "tmpfs", 0, "size=20m") == 0;
  }
  ~SmallDisk() {
    if (mounted) umount(path.c_str());
  }
  fs::path path;
  bool mounted = false;
};

TEST(FullDisk, ASmallFilesystemEndsTheRunCleanlyWithTheLostDataStatus) {
  if (geteuid() != 0) GTEST_SKIP() << "mounting a tmpfs needs root; FullDisk.AFileSizeLimit... covers any user";
  const fs::path at = binary_dir() / "test_output" / "full_disk_tmpfs";
  umount((at / "disk").c_str());  // a run killed before its end left it mounted: fresh_dir cannot remove it
  const fs::path dir = fresh_dir("full_disk_tmpfs");
  const SmallDisk disk(dir / "disk");
  ASSERT_TRUE(disk.mounted) << "mount a 20 MB tmpfs on " << disk.path;
  const fs::path stack = disk.path / "crawl";
  const int status =
      run_logged("bash -c '" + kTecs + " launch " + kCrawl + " --out " + stack.string() + " > " + (dir / "launch.out").string() + "'",
                 dir / "launch.err", 120);
  EXPECT_EQ(status, 3) << read_text(dir / "launch.err");
  expect_every_file_valid(stack, read_text(dir / "launch.out"), dir, "No space left on device");
}

TEST(FullDisk, AFileSizeLimitEndsTheRunCleanlyWithTheLostDataStatus) {
  const fs::path dir = fresh_dir("full_disk_fsize");
  const fs::path stack = dir / "crawl";
  // 16 MB a file: recording.mcap reaches it first (about 0.25 GB for the whole crawl).
  const int status = run_logged("bash -c 'ulimit -f 16384 && exec " + kTecs + " launch " + kCrawl + " --out " + stack.string() + " > " +
                                    (dir / "launch.out").string() + "'",
                                dir / "launch.err", 120);
  EXPECT_EQ(status, 3) << read_text(dir / "launch.err");
  expect_every_file_valid(stack, read_text(dir / "launch.out"), dir, "File too large");
}

}  // namespace
}  // namespace tecs::testing
