#include "sim/flight_controller/pty_endpoint.hpp"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cstring>

namespace imitfilm::sim::fc {

PtyEndpoint::~PtyEndpoint() { close(); }

bool PtyEndpoint::open(const std::string& link_path) {
  close();
  link_path_ = link_path;
  master_ = posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0) {
    error_ = std::string("posix_openpt: ") + std::strerror(errno);
    close();
    return false;
  }
  char name[128];
  if (ptsname_r(master_, name, sizeof name) != 0) {
    error_ = std::string("ptsname_r: ") + std::strerror(errno);
    close();
    return false;
  }
  slave_path_ = name;
  slave_keep_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (slave_keep_ < 0) {
    error_ = "open " + slave_path_ + ": " + std::strerror(errno);
    close();
    return false;
  }
  termios tio{};
  if (tcgetattr(slave_keep_, &tio) == 0) {
    cfmakeraw(&tio);
    tcsetattr(slave_keep_, TCSANOW, &tio);
  }
  if (!link_path_.empty()) {
    ::unlink(link_path_.c_str());
    if (::symlink(slave_path_.c_str(), link_path_.c_str()) != 0) {
      error_ = "symlink " + link_path_ + ": " + std::strerror(errno);
      close();
      return false;
    }
  }
  error_.clear();
  return true;
}

void PtyEndpoint::close() {
  if (master_ >= 0) ::close(master_);
  if (slave_keep_ >= 0) ::close(slave_keep_);
  master_ = slave_keep_ = -1;
  if (!link_path_.empty()) ::unlink(link_path_.c_str());
}

std::size_t PtyEndpoint::read(std::uint8_t* buf, std::size_t cap) {
  if (master_ < 0) return 0;
  const ssize_t n = ::read(master_, buf, cap);
  return n > 0 ? static_cast<std::size_t>(n) : 0;
}

std::size_t PtyEndpoint::write(const std::uint8_t* data, std::size_t n) {
  if (master_ < 0 || n == 0) return 0;
  const ssize_t w = ::write(master_, data, n);
  return w > 0 ? static_cast<std::size_t>(w) : 0;
}

namespace {
std::size_t readable(int fd) {
  int n = 0;
  if (fd < 0 || ::ioctl(fd, FIONREAD, &n) != 0 || n < 0) return 0;
  return static_cast<std::size_t>(n);
}
bool wait_for(int fd, std::size_t n, int timeout_ms) {
  if (fd < 0) return true;
  // Polls every 200 us: POLLIN says only that one byte is there, not n. Bounded by timeout_ms.
  const int rounds = timeout_ms > 0 ? timeout_ms * 5 : 0;
  for (int i = 0; i <= rounds; ++i) {
    if (readable(fd) >= n) return true;
    if (i < rounds) ::usleep(200);
  }
  return false;
}
}  // namespace

std::size_t PtyEndpoint::readable_at_master() const { return readable(master_); }
std::size_t PtyEndpoint::readable_at_slave() const { return readable(slave_keep_); }
bool PtyEndpoint::wait_readable_at_master(std::size_t n, int timeout_ms) const {
  return wait_for(master_, n, timeout_ms);
}
bool PtyEndpoint::wait_readable_at_slave(std::size_t n, int timeout_ms) const {
  return wait_for(slave_keep_, n, timeout_ms);
}

bool PtyEndpoint::wait_readable(int timeout_ms) {
  if (master_ < 0) return false;
  pollfd p{master_, POLLIN, 0};
  return ::poll(&p, 1, timeout_ms) > 0 && (p.revents & POLLIN) != 0;
}

}  // namespace imitfilm::sim::fc
