#pragma once
// RecordedStream: the flight-log backend of a byte stream (serial port, pty, USB adapter). On the
// board and in simulation it forwards to the real stream and records what every read returned
// (status and bytes, as a serial_rx input) and every write (serial_tx output). In replay it never
// touches a device: reads return exactly what was recorded, writes are compared with the log. The
// DJI link and slcan on top of it cannot tell the difference, which is what makes them replayable.
//
// The stream is used by one task; that task binds its TaskContext before using it in a job.

#include <cstdint>

#include "hal/io/byte_stream.hpp"
#include "rt/task.hpp"

namespace imitfilm::hal {

class RecordedStream final : public ByteStream {
 public:
  // `live` may be null when only replaying. `channel` names the port in the log.
  RecordedStream(ByteStream* live, std::uint16_t channel) : live_(live), channel_(channel) {}
  void bind(rt::TaskContext* ctx) { ctx_ = ctx; }
  // The device behind it (null: replay only, or no such device). Set before the first job.
  void set_live(ByteStream* live) { live_ = live; }

  IoResult read(std::uint8_t* buffer, std::size_t capacity) override;
  IoResult write(const std::uint8_t* data, std::size_t size) override;
  bool wait_readable(int timeout_ms) override;

  static constexpr std::size_t kMaxChunk = 512;  // bytes recorded per read at most
  // Write results are recorded as input_bytes on the port's channel with this bit set.
  static constexpr std::uint16_t kWriteResultChannel = 0x8000;

 private:
  ByteStream* live_;
  std::uint16_t channel_;
  rt::TaskContext* ctx_ = nullptr;
};

}  // namespace imitfilm::hal
