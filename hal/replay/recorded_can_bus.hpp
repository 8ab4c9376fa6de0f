#pragma once
// RecordedCanBus: the flight-log backend of a CAN bus (SocketCAN, slcan, memory). Live it forwards
// to the bus and records every receive() result (status and frame, can_rx) and every send() (the
// frame as can_tx output, its status as an input); in replay it returns what was recorded and never
// touches a bus.

#include <cstdint>

#include "hal/can/can_bus.hpp"
#include "rt/task.hpp"

namespace imitfilm::hal {

class RecordedCanBus final : public can::CanBus {
 public:
  RecordedCanBus(can::CanBus* live, std::uint16_t channel) : live_(live), channel_(channel) {}
  void bind(rt::TaskContext* ctx) { ctx_ = ctx; }
  // The device behind it (null: replay only, or no such device). Set before the first job.
  void set_live(can::CanBus* live) { live_ = live; }
  can::CanStatus send(const can::CanFrame& frame) override;
  can::CanStatus receive(can::CanFrame& out) override;
  static constexpr std::uint16_t kSendResultChannel = 0x8000;

 private:
  can::CanBus* live_;
  std::uint16_t channel_;
  rt::TaskContext* ctx_ = nullptr;
};

// The frame's content as the log stores it: u32 id | extended << 31 | remote << 30 | error << 29,
// u8 dlc, u8 data[8], u64 timestamp_us (22 bytes).
inline constexpr std::size_t kCanRecordBytes = 22;
void encode_can_frame(const can::CanFrame& f, std::uint8_t out[kCanRecordBytes]);
can::CanFrame decode_can_frame(const std::uint8_t in[kCanRecordBytes]);

}  // namespace imitfilm::hal
