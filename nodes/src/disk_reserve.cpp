#include "tecs/nodes/disk_reserve.hpp"

#include <cerrno>
#include <system_error>

#include <fcntl.h>
#include <unistd.h>

#include "tecs/exec/log.hpp"

namespace tecs::nodes {

DiskReserve::DiskReserve(const std::filesystem::path& dir) : file_(dir / ".tecs-reserve") {
  const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fd < 0) {
    exec::log::warn("{}: cannot keep room for the run's last files: {}", file_.string(), std::generic_category().message(errno));
    return;
  }
  const int error = ::posix_fallocate(fd, 0, kBytes);
  ::close(fd);
  held_ = error == 0;
  if (!held_) {
    exec::log::warn("{}: cannot keep {} bytes for the run's last files: {}", file_.string(), kBytes,
                    std::generic_category().message(error));
    std::error_code no_matter;
    std::filesystem::remove(file_, no_matter);
  }
}

DiskReserve::~DiskReserve() { release(); }

void DiskReserve::release() {
  if (!held_) return;
  held_ = false;
  std::error_code no_matter;
  std::filesystem::remove(file_, no_matter);
}

}  // namespace tecs::nodes
