#include "hal/dji/link.hpp"

#include <cstring>

namespace imitfilm::hal::dji {

const char* to_string(LinkEventKind k) {
  switch (k) {
    case LinkEventKind::kAck: return "ack";
    case LinkEventKind::kRequestTimeout: return "request timeout";
    case LinkEventKind::kLinkUp: return "link up";
    case LinkEventKind::kLinkLost: return "link lost";
    case LinkEventKind::kAuthorityLost: return "authority lost";
    case LinkEventKind::kStreamClosed: return "stream closed";
    case LinkEventKind::kStreamOpened: return "stream opened";
  }
  return "unknown";
}

DjiLink::DjiLink(ByteStream& stream, const LinkConfig& config) : stream_(stream), config_(config) {
  if (config_.ack_timeout_us < kMinAckTimeoutUs) config_.ack_timeout_us = kMinAckTimeoutUs;
}

void DjiLink::reset() {
  parser_ = StreamParser{};
  sessions_ = SessionTable{};
  telemetry_ = Telemetry{};
  tx_head_ = tx_size_ = 0;
  ev_head_ = ev_size_ = 0;
  state_ = State::kNeverUp;
  stream_open_ = true;
  last_telemetry_us_ = 0;
  stats_ = LinkStats{};
}

Status DjiLink::queue_tx(const std::uint8_t* frame, std::size_t size) {
  if (kTxBufferSize - tx_size_ < size) {
    ++stats_.tx_dropped;
    return Status::kTxFull;  // never block the control loop; the caller sends again next tick
  }
  for (std::size_t i = 0; i < size; ++i) tx_[(tx_head_ + tx_size_ + i) % kTxBufferSize] = frame[i];
  tx_size_ += size;
  flush_tx();
  return Status::kOk;
}

void DjiLink::flush_tx() {
  // At most two writes: the ring's two contiguous pieces.
  for (int piece = 0; piece < 2 && tx_size_ > 0; ++piece) {
    const std::size_t contiguous = tx_head_ + tx_size_ <= kTxBufferSize ? tx_size_ : kTxBufferSize - tx_head_;
    const IoResult r = stream_.write(tx_ + tx_head_, contiguous);
    if (r.status != IoStatus::kOk) {
      // The stream is closed: what is queued will never arrive in one piece; drop it so a reopened
      // stream starts on a frame boundary.
      if (r.status == IoStatus::kClosed || r.status == IoStatus::kError) {
        tx_head_ = tx_size_ = 0;
      }
      return;
    }
    stats_.bytes_out += r.bytes;
    tx_head_ = (tx_head_ + r.bytes) % kTxBufferSize;
    tx_size_ -= r.bytes;
    if (tx_size_ == 0) tx_head_ = 0;
    if (r.bytes < contiguous) return;  // device full: the rest goes next poll
  }
}

Status DjiLink::send_unacked(std::uint8_t cmd_set, std::uint8_t cmd_id, const std::uint8_t* payload,
                             std::size_t payload_size) {
  if (!stream_open_) return Status::kNotConnected;
  std::uint8_t frame[kMaxFrameSize];
  std::size_t size = 0;
  FrameHeader h;
  h.session = 0;
  h.seq = sessions_.next_seq();
  const Status s = encode_command(h, cmd_set, cmd_id, payload, payload_size, frame, sizeof frame, size);
  if (s != Status::kOk) return s;
  return queue_tx(frame, size);
}

Status DjiLink::send_request(std::uint8_t cmd_set, std::uint8_t cmd_id, const std::uint8_t* payload,
                             std::size_t payload_size, std::uint64_t now_us, std::uint8_t* session,
                             std::uint16_t* seq) {
  if (!stream_open_) return Status::kNotConnected;
  const PendingRequest* r = nullptr;
  const Status s = sessions_.open(cmd_set, cmd_id, payload, payload_size, now_us, config_.ack_timeout_us,
                                  config_.retries, r);
  if (s != Status::kOk) return s;
  if (session != nullptr) *session = r->session;
  if (seq != nullptr) *seq = r->seq;
  // A full ring is not an error here: the request stays in flight and the resend timer sends it.
  (void)queue_tx(r->frame, r->frame_size);
  return Status::kOk;
}

void DjiLink::push_event(const LinkEvent& ev) {
  if (ev_size_ == kEventQueueSize) {
    ++stats_.events_dropped;
    return;
  }
  events_[(ev_head_ + ev_size_) % kEventQueueSize] = ev;
  ++ev_size_;
}

bool DjiLink::next_event(LinkEvent& ev) {
  if (ev_size_ == 0) return false;
  ev = events_[ev_head_];
  ev_head_ = (ev_head_ + 1) % kEventQueueSize;
  --ev_size_;
  return true;
}

void DjiLink::stream_closed(int error_number, std::uint64_t now_us) {
  if (!stream_open_) return;
  stream_open_ = false;
  parser_.reset();
  sessions_.clear();  // the far end will not answer requests of the old connection
  tx_head_ = tx_size_ = 0;
  LinkEvent ev;
  ev.kind = LinkEventKind::kStreamClosed;
  ev.at_us = now_us;
  ev.error_number = error_number;
  push_event(ev);
}

void DjiLink::handle_frame(const FrameView& f, std::uint64_t now_us) {
  ++stats_.frames_in;
  if (f.header.ack) {
    PendingRequest r;
    if (!sessions_.match_ack(f.header.session, f.header.seq, r)) {
      ++stats_.stale_acks;  // a late ACK of a resent request, or not ours
      return;
    }
    LinkEvent ev;
    ev.kind = LinkEventKind::kAck;
    ev.at_us = now_us;
    ev.cmd_set = r.cmd_set;
    ev.cmd_id = r.cmd_id;
    ev.session = r.session;
    ev.seq = r.seq;
    ev.sends = r.sends;
    ev.ack_size = f.data_size;
    const std::size_t n = f.data_size < LinkEvent::kMaxAckData ? f.data_size : LinkEvent::kMaxAckData;
    std::memcpy(ev.ack_data, f.data, n);
    push_event(ev);
    return;
  }
  if (!f.is_command()) {
    ++stats_.unknown_frames;
    return;
  }
  if (f.cmd_set() == cmd::kSetPush && f.cmd_id() == cmd::kIdTelemetry) {
    if (decode(f.payload(), f.payload_size(), telemetry_) != Status::kOk) {
      ++stats_.bad_telemetry;
      return;
    }
    ++stats_.telemetry_in;
    last_telemetry_us_ = now_us;
    if (state_ != State::kUp) {
      state_ = State::kUp;
      LinkEvent ev;
      ev.kind = LinkEventKind::kLinkUp;
      ev.at_us = now_us;
      push_event(ev);
    }
    return;
  }
  if (f.cmd_set() == cmd::kSetPush && f.cmd_id() == cmd::kIdAuthorityLost) {
    AuthorityLostPush push;
    if (decode(f.payload(), f.payload_size(), push) != Status::kOk) {
      ++stats_.unknown_frames;
      return;
    }
    LinkEvent ev;
    ev.kind = LinkEventKind::kAuthorityLost;
    ev.at_us = now_us;
    ev.reason = push.reason;
    push_event(ev);
    return;
  }
  ++stats_.unknown_frames;
}

void DjiLink::read_stream(std::uint64_t now_us) {
  std::uint8_t chunk[512];
  std::size_t total = 0;
  while (total < kMaxReadPerPoll) {
    const IoResult r = stream_.read(chunk, sizeof chunk);
    if (r.status == IoStatus::kWouldBlock) break;
    if (r.status == IoStatus::kClosed || r.status == IoStatus::kError) {
      stream_closed(r.error_number, now_us);
      break;
    }
    if (r.bytes == 0) break;
    if (!stream_open_) {
      stream_open_ = true;
      LinkEvent ev;
      ev.kind = LinkEventKind::kStreamOpened;
      ev.at_us = now_us;
      push_event(ev);
    }
    total += r.bytes;
    stats_.bytes_in += r.bytes;
    std::size_t fed = 0;
    // Bounded: each pass either feeds bytes or drains at least one event (the parser holds two
    // maximum frames, so a drained parser always takes a whole chunk).
    while (fed < r.bytes) {
      fed += parser_.feed(chunk + fed, r.bytes - fed);
      ParseEvent pe;
      while (parser_.next(pe)) {
        if (pe.kind == ParseEvent::Kind::kFrame) handle_frame(pe.frame, now_us);
      }
    }
  }
}

void DjiLink::poll(std::uint64_t now_us) {
  read_stream(now_us);
  if (!stream_open_) {
    // A closed stream may reopen underneath us (the serial supervisor reconnects): probe it with a
    // zero-length write, which costs one call and tells us nothing is lost.
    const IoResult w = stream_.write(nullptr, 0);
    if (w.status == IoStatus::kOk) {
      stream_open_ = true;
      LinkEvent ev;
      ev.kind = LinkEventKind::kStreamOpened;
      ev.at_us = now_us;
      push_event(ev);
    }
  }
  DueRequest due;
  while (sessions_.poll_due(now_us, due)) {
    if (due.kind == DueRequest::Kind::kResend) {
      ++stats_.resends;
      (void)queue_tx(due.request->frame, due.request->frame_size);
    } else {
      ++stats_.timeouts;
      LinkEvent ev;
      ev.kind = LinkEventKind::kRequestTimeout;
      ev.at_us = now_us;
      ev.cmd_set = due.request->cmd_set;
      ev.cmd_id = due.request->cmd_id;
      ev.session = due.request->session;
      ev.seq = due.request->seq;
      ev.sends = due.request->sends;
      push_event(ev);
    }
  }
  if (state_ == State::kUp && now_us >= last_telemetry_us_ &&
      now_us - last_telemetry_us_ >= config_.telemetry_timeout_us) {
    state_ = State::kLost;
    LinkEvent ev;
    ev.kind = LinkEventKind::kLinkLost;
    ev.at_us = now_us;
    push_event(ev);
  }
  flush_tx();
}

}  // namespace imitfilm::hal::dji
