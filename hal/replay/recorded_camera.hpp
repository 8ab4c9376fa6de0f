#pragma once
// RecordedCamera: the flight-log backend of a camera (V4L2, raw file, simulator). Live it forwards to
// the camera and records each grab's status, frame info and 640x480 luma (camera_frame); in replay
// it returns the recorded frames and never opens a device. Holds one frame of staging storage
// (300 KiB): give it static storage.

#include <cstdint>

#include "hal/camera/camera.hpp"
#include "rt/task.hpp"

namespace imitfilm::hal {

class RecordedCamera final : public camera::Camera {
 public:
  RecordedCamera(camera::Camera* live, std::uint16_t channel) : live_(live), channel_(channel) {}
  void bind(rt::TaskContext* ctx) { ctx_ = ctx; }
  // The device behind it (null: replay only, or no such device). Set before the first job.
  void set_live(camera::Camera* live) { live_ = live; }
  camera::CameraStatus grab(std::uint8_t* luma, std::size_t capacity, camera::FrameInfo& info, int timeout_ms) override;

  // u8 status, u64 timestamp_us, u32 sequence, u32 dropped, then the luma of a kOk frame.
  static constexpr std::size_t kHeaderBytes = 17;

 private:
  camera::Camera* live_;
  std::uint16_t channel_;
  rt::TaskContext* ctx_ = nullptr;
  std::uint8_t staging_[kHeaderBytes + camera::kFrameBytes] = {};
};

}  // namespace imitfilm::hal
