#pragma once
// The runtime's end of the OSDK link: frames out through a bounded transmit ring, bytes in through
// the stream parser, ACK matching and resend through the session table, and supervision:
//   - telemetry watchdog: no telemetry push for telemetry_timeout_us (200 ms) -> kLinkLost;
//     the next push -> kLinkUp (REQ DJI-LNK-001)
//   - push 0x02/0x01 -> kAuthorityLost (REQ DJI-LNK-002)
//   - the byte stream closing / coming back -> kStreamClosed / kStreamOpened (REQ DJI-LNK-003)
// Everything the runtime must react to comes out of next_event(); the latest telemetry is state.
// poll(now_us) does bounded work (at most kMaxReadPerPoll bytes read, kTxBufferSize written).
// No allocation, no blocking, time passed in.

#include <cstddef>
#include <cstdint>

#include "hal/dji/messages.hpp"
#include "hal/dji/parser.hpp"
#include "hal/dji/session.hpp"
#include "hal/dji/status.hpp"
#include "hal/dji/telemetry.hpp"
#include "hal/io/byte_stream.hpp"

namespace imitfilm::hal::dji {

struct LinkConfig {
  std::uint32_t telemetry_timeout_us = 200000;  // DESIGN.md s.7: telemetry silent 200 ms
  std::uint32_t ack_timeout_us = 100000;        // per try; at least kMinAckTimeoutUs
  std::uint8_t retries = 3;                     // resends after the first send
};

enum class LinkEventKind : std::uint8_t {
  kAck,             // a request was answered: cmd_set/id, session, seq, ack data
  kRequestTimeout,  // a request got no ACK after 1 + retries sends
  kLinkUp,          // first telemetry, or telemetry back after kLinkLost
  kLinkLost,        // no telemetry for telemetry_timeout_us
  kAuthorityLost,   // push 0x02/0x01 (reason in `reason`, 0x04: taken away)
  kStreamClosed,    // the byte stream reported closed or an error (error_number: errno)
  kStreamOpened,    // bytes flow again after kStreamClosed
};
const char* to_string(LinkEventKind k);

struct LinkEvent {
  static constexpr std::size_t kMaxAckData = 64;
  LinkEventKind kind = LinkEventKind::kAck;
  std::uint64_t at_us = 0;
  std::uint8_t cmd_set = 0, cmd_id = 0, session = 0;
  std::uint16_t seq = 0;
  std::uint8_t sends = 0;
  std::uint16_t ack_size = 0;  // bytes of ack data (may exceed kMaxAckData: then truncated)
  std::uint8_t ack_data[kMaxAckData] = {};
  std::uint8_t reason = 0;
  int error_number = 0;

  // The 16-bit result code most ACKs start with (0 when there is none).
  std::uint16_t ack_result() const {
    return ack_size >= 2 ? static_cast<std::uint16_t>(ack_data[0] | (ack_data[1] << 8)) : 0;
  }
};

struct LinkStats {
  std::uint64_t bytes_in = 0, bytes_out = 0;
  std::uint64_t frames_in = 0, telemetry_in = 0, bad_telemetry = 0, unknown_frames = 0;
  std::uint64_t stale_acks = 0, resends = 0, timeouts = 0;
  std::uint64_t tx_dropped = 0;  // frames refused because the transmit ring was full
  std::uint64_t events_dropped = 0;
};

class DjiLink {
 public:
  static constexpr std::size_t kTxBufferSize = 4096;
  static constexpr std::size_t kMaxReadPerPoll = 4096;
  static constexpr std::size_t kEventQueueSize = 32;

  explicit DjiLink(ByteStream& stream, const LinkConfig& config = LinkConfig{});
  // Back to the state of a new link on the same stream (a new flight, or a replay of one): parser,
  // sessions, queues, telemetry, supervision and statistics.
  void reset();

  // Session 0 (no ACK): setpoints and gimbal commands.
  Status send_unacked(std::uint8_t cmd_set, std::uint8_t cmd_id, const std::uint8_t* payload,
                      std::size_t payload_size);
  // An acknowledged request on a free session 2..31; `session`/`seq` say where it went.
  Status send_request(std::uint8_t cmd_set, std::uint8_t cmd_id, const std::uint8_t* payload,
                      std::size_t payload_size, std::uint64_t now_us, std::uint8_t* session = nullptr,
                      std::uint16_t* seq = nullptr);

  // Typed helpers.
  template <class T>
  Status send(const T& msg) {
    std::uint8_t buf[T::kSize];
    std::size_t n = 0;
    const Status s = encode(msg, buf, sizeof buf, n);
    return s != Status::kOk ? s : send_unacked(T::kSet, T::kId, buf, n);
  }
  template <class T>
  Status request(const T& msg, std::uint64_t now_us, std::uint8_t* session = nullptr) {
    std::uint8_t buf[T::kSize];
    std::size_t n = 0;
    const Status s = encode(msg, buf, sizeof buf, n);
    return s != Status::kOk ? s : send_request(T::kSet, T::kId, buf, n, now_us, session);
  }

  // Reads, parses, matches ACKs, resends, runs the watchdog, flushes the transmit ring.
  void poll(std::uint64_t now_us);

  bool next_event(LinkEvent& ev);

  bool link_up() const { return state_ == State::kUp; }
  bool stream_open() const { return stream_open_; }
  // Latest value of each telemetry item (present = union of items seen so far).
  const Telemetry& telemetry() const { return telemetry_; }
  std::uint64_t last_telemetry_us() const { return last_telemetry_us_; }
  const LinkStats& stats() const { return stats_; }
  const ParserStats& parser_stats() const { return parser_.stats(); }
  std::size_t requests_in_flight() const { return sessions_.in_flight(); }

 private:
  enum class State : std::uint8_t { kNeverUp, kUp, kLost };

  Status queue_tx(const std::uint8_t* frame, std::size_t size);
  void flush_tx();
  void read_stream(std::uint64_t now_us);
  void handle_frame(const FrameView& f, std::uint64_t now_us);
  void push_event(const LinkEvent& ev);
  void stream_closed(int error_number, std::uint64_t now_us);

  ByteStream& stream_;
  LinkConfig config_;
  StreamParser parser_;
  SessionTable sessions_;
  Telemetry telemetry_;
  std::uint8_t tx_[kTxBufferSize] = {};
  std::size_t tx_head_ = 0, tx_size_ = 0;  // ring
  LinkEvent events_[kEventQueueSize] = {};
  std::size_t ev_head_ = 0, ev_size_ = 0;
  State state_ = State::kNeverUp;
  bool stream_open_ = true;
  std::uint64_t last_telemetry_us_ = 0;
  LinkStats stats_{};
};

}  // namespace imitfilm::hal::dji
