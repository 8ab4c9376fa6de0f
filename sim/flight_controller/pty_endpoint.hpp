#pragma once
// The flight controller's end of a pseudo-terminal: posix_openpt master, a slave the runtime opens
// like a UART, and optionally a stable symlink to the slave (the slave's /dev/pts/N changes every
// time the "device" is recreated, the symlink does not). The endpoint keeps one slave fd open
// itself, set raw, so that the slave never echoes and the master never sees EIO while the runtime
// reopens its side.

#include <cstddef>
#include <cstdint>
#include <string>

namespace imitfilm::sim::fc {

class PtyEndpoint {
 public:
  PtyEndpoint() = default;
  ~PtyEndpoint();
  PtyEndpoint(const PtyEndpoint&) = delete;
  PtyEndpoint& operator=(const PtyEndpoint&) = delete;

  // Creates the pty; when link_path is not empty, (re)points that symlink at the slave.
  // False with error() set on failure.
  bool open(const std::string& link_path = {});
  // Hangs up: closes master and slave (the runtime's reads get EIO) and removes the symlink.
  void close();
  bool is_open() const { return master_ >= 0; }

  const std::string& slave_path() const { return slave_path_; }
  // What the runtime should open: the symlink when there is one, else the slave.
  const std::string& device_path() const { return link_path_.empty() ? slave_path_ : link_path_; }
  const std::string& error() const { return error_; }

  // Non-blocking; return bytes moved, 0 when nothing (or closed).
  std::size_t read(std::uint8_t* buf, std::size_t cap);
  std::size_t write(const std::uint8_t* data, std::size_t n);
  bool wait_readable(int timeout_ms);

  // Bytes waiting to be read at each end: at the master (what the runtime wrote, not yet read by
  // the FC) and at the slave (what the FC wrote, not yet read by the runtime; the tty's input queue
  // is shared by every fd of the slave, so the endpoint's own fd sees the runtime's). 0 when closed.
  std::size_t readable_at_master() const;
  std::size_t readable_at_slave() const;
  // Waits until at least `n` bytes are readable at that end, at most timeout_ms. A pty delivers a
  // write asynchronously (the kernel's flip-buffer work), so "written" is not yet "readable"; a
  // lockstep harness waits for all of it, or its flights depend on the machine's load. True when
  // they arrived (or the pty is closed: nothing will), false on timeout.
  bool wait_readable_at_master(std::size_t n, int timeout_ms) const;
  bool wait_readable_at_slave(std::size_t n, int timeout_ms) const;

 private:
  int master_ = -1;
  int slave_keep_ = -1;
  std::string slave_path_;
  std::string link_path_;
  std::string error_;
};

}  // namespace imitfilm::sim::fc
