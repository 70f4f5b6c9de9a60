#pragma once
// Room kept for a run's last words. The plant takes 1 MiB of its output folder's filesystem
// at start-up (OUT/.tecs-reserve, allocated, not sparse) and gives it back when a write fails
// for want of space: the run then stops at a tick boundary, and summary.json, rate_group.json,
// recording.json, the other nodes' health reports and launch.json (a few kB each) still fit.
// Removed when the run ends, whatever its end.

#include <filesystem>

namespace tecs::nodes {

class DiskReserve {
 public:
  static constexpr long kBytes = 1L << 20;

  //! Allocates the reserve in `dir`; a filesystem already too full is logged, not refused.
  explicit DiskReserve(const std::filesystem::path& dir);
  ~DiskReserve();
  DiskReserve(const DiskReserve&) = delete;
  DiskReserve& operator=(const DiskReserve&) = delete;

  //! Gives the space back (idempotent).
  void release();

 private:
  std::filesystem::path file_;
  bool held_ = false;
};

}  // namespace tecs::nodes
