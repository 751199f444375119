#include "hal/can/can_source.h"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <stdexcept>

namespace vmsim::hal::can {

namespace {

constexpr int kMaxFramesPerPoll = 4096;  // bounds the time of one poll under a frame flood

std::uint32_t flagged_id(const CanSignal& s) noexcept { return s.extended ? (s.id | CAN_EFF_FLAG) : s.id; }

void check(bool ok, const CanSourceConfig& c, const std::string& what) {
  if (!ok) throw std::invalid_argument("CAN source '" + c.name + "': " + what);
}

void validate_signal(const CanSourceConfig& c, const CanSignal& s, const std::string& where) {
  check(s.extended ? s.id <= CAN_EFF_MASK : s.id <= CAN_SFF_MASK, c,
        where + ": identifier " + std::to_string(s.id) + " does not fit " + (s.extended ? "29" : "11") +
            " bits");
  check(s.field.length >= 1 && s.field.length <= 64, c, where + ": length must be 1..64 bits");
  check(s.field.start_bit >= 0 && bytes_needed(s.field) <= (c.fd ? 64 : 8), c,
        where + ": the bits do not fit a " + (c.fd ? "64" : "8") + "-byte frame");
}

}  // namespace

struct CanSource::Frame {
  union {
    canfd_frame cf;
    std::uint8_t bytes[128];  // larger than any CAN frame: oversized garbage reads show as such
  };
};

int open_can_socket(const CanSourceConfig& c, const char** error) noexcept {
  const int s = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (s < 0) {
    *error = "cannot create a CAN socket (kernel without CAN support?)";
    return -1;
  }
  const unsigned idx = ::if_nametoindex(c.interface.c_str());
  if (idx == 0) {
    ::close(s);
    *error = "no such CAN interface";
    return -1;
  }
  // Kernel filters: only the frames the source decodes (and error frames) wake us up.
  can_filter filters[32];
  int nf = 0;
  if (c.protocol != Protocol::generic) {
    const std::uint32_t pgn = c.protocol == Protocol::j1939_bjm ? bjm_pgn(c.message) : ejm_pgn(c.message);
    const std::uint32_t sa = c.source_address >= 0 ? static_cast<std::uint32_t>(c.source_address) : 0u;
    filters[nf].can_id = CAN_EFF_FLAG | pgn << 8 | sa;
    filters[nf].can_mask = CAN_EFF_FLAG | CAN_RTR_FLAG | 0x3FFFFu << 8 | (c.source_address >= 0 ? 0xFFu : 0u);
    ++nf;
  } else {
    for (const auto* list : {&c.axis_signals, &c.button_signals}) {
      for (const auto& sig : *list) {
        if (nf == 32) break;
        filters[nf].can_id = flagged_id(sig);
        filters[nf].can_mask = CAN_EFF_FLAG | CAN_RTR_FLAG | (sig.extended ? CAN_EFF_MASK : CAN_SFF_MASK);
        ++nf;
      }
    }
  }
  const bool filters_ok = nf < 32;  // more distinct signals than filters: receive everything
  if (filters_ok &&
      ::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FILTER, filters,
                   static_cast<socklen_t>(static_cast<std::size_t>(nf) * sizeof(can_filter))) != 0) {
    ::close(s);
    *error = "setsockopt CAN_RAW_FILTER failed";
    return -1;
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof err_mask) != 0) {
    ::close(s);
    *error = "setsockopt CAN_RAW_ERR_FILTER failed";
    return -1;
  }
  if (c.fd) {
    const int on = 1;
    if (::setsockopt(s, SOL_CAN_RAW, CAN_RAW_FD_FRAMES, &on, sizeof on) != 0) {
      ::close(s);
      *error = "the kernel refuses CAN FD frames on this socket";
      return -1;
    }
  }
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = static_cast<int>(idx);
  if (::bind(s, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    ::close(s);
    *error = "cannot bind to the CAN interface";
    return -1;
  }
  return s;
}

CanSource::CanSource(CanSourceConfig config, SocketOpener opener)
    : config_(std::move(config)), opener_(std::move(opener)), mapper_(config_.mapping) {
  const auto& c = config_;
  check(c.timeout_s > 0.0, c, "timeout_s must be > 0");
  check(c.reopen_interval_s > 0.0, c, "reopen_interval_s must be > 0");
  if (c.protocol != Protocol::generic) {
    const bool bjm = c.protocol == Protocol::j1939_bjm;
    check(c.message >= 1 && c.message <= 3, c, "message must be 1, 2 or 3");
    check(c.source_address >= -1 && c.source_address <= 253, c, "source_address must be 0..253 (or -1: any)");
    const int num_axes = bjm ? 2 : 3;
    for (const auto& a : c.mapping.axes) {
      check(a.source >= 0 && a.source < num_axes, c,
            "axis field " + std::to_string(a.source) + " does not exist in " +
                (bjm ? "BJM (x, y)" : "EJM (x, y, theta)"));
    }
    for (const auto& b : c.mapping.buttons) {
      check(bjm, c, "EJM has no buttons");
      check(b.source >= 1 && b.source <= 12, c, "BJM buttons are 1..12, not " + std::to_string(b.source));
    }
    ids_.push_back({CAN_EFF_FLAG | bjm_pgn(1), -1.0});  // one slot: matched by PGN and SA below
  } else {
    for (std::size_t i = 0; i < c.axis_signals.size(); ++i)
      validate_signal(c, c.axis_signals[i], "axis signal " + std::to_string(i));
    for (std::size_t i = 0; i < c.button_signals.size(); ++i)
      validate_signal(c, c.button_signals[i], "button signal " + std::to_string(i));
    for (const auto& a : c.mapping.axes)
      check(a.source >= 0 && static_cast<std::size_t>(a.source) < c.axis_signals.size(), c,
            "axis refers to signal " + std::to_string(a.source) + ", which is not defined");
    for (const auto& b : c.mapping.buttons)
      check(b.source >= 0 && static_cast<std::size_t>(b.source) < c.button_signals.size(), c,
            "button refers to signal " + std::to_string(b.source) + ", which is not defined");
    for (const auto* list : {&c.axis_signals, &c.button_signals}) {
      for (const auto& sig : *list) {
        bool seen = false;
        for (const auto& slot : ids_) seen = seen || slot.can_id == flagged_id(sig);
        if (!seen) ids_.push_back({flagged_id(sig), -1.0});
      }
    }
    check(!ids_.empty(), c, "the generic layout defines no signals");
  }
  axis_raw_.assign(c.protocol == Protocol::generic ? c.axis_signals.size() : 3, 0.0);
  button_raw_.assign(c.protocol == Protocol::generic ? c.button_signals.size() : 13, 0);
  if (!opener_) opener_ = [this](const char** e) { return open_can_socket(config_, e); };
}

CanSource::~CanSource() { close(); }

bool CanSource::try_open(double now_s) noexcept {
  const char* err = "cannot open";
  const int fd = opener_(&err);
  if (fd < 0) {
    status_.connected = false;
    status_.fault = true;
    status_.last_fault = err;
    next_open_s_ = now_s + config_.reopen_interval_s;
    return false;
  }
  fd_ = fd;
  if (ever_opened_) ++status_.reconnects;
  ever_opened_ = true;
  status_.connected = true;
  for (auto& slot : ids_) slot.last_s = -1.0;
  first_poll_s_ = -1.0;
  startup_timeout_counted_ = false;
  return true;
}

bool CanSource::open() {
  if (fd_ >= 0) return true;
  return try_open(0.0);
}

void CanSource::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  status_.connected = false;
}

void CanSource::lose(const char* why, double now_s, bool close_socket) noexcept {
  if (close_socket && fd_ >= 0) {
    ::close(fd_);
    fd_ = -1;
    next_open_s_ = now_s + config_.reopen_interval_s;
  }
  status_.connected = false;
  status_.fault = true;
  status_.last_fault = why;
  for (auto& slot : ids_) slot.last_s = -1.0;
  was_valid_ = false;
}

void CanSource::handle_frame(const Frame& f, double now_s) noexcept {
  const canid_t id = f.cf.can_id;
  if (id & CAN_ERR_FLAG) {
    ++status_.error_frames;
    if (id & CAN_ERR_BUSOFF) {
      status_.fault = true;
      status_.last_fault = "CAN bus-off";
    }
    return;
  }
  if (id & CAN_RTR_FLAG) return;
  const std::uint8_t* d = f.cf.data;
  const std::size_t len = f.cf.len;

  if (config_.protocol != Protocol::generic) {
    if (!(id & CAN_EFF_FLAG)) return;
    const std::uint32_t id29 = id & CAN_EFF_MASK;
    const bool bjm = config_.protocol == Protocol::j1939_bjm;
    if (j1939_pgn(id29) != (bjm ? bjm_pgn(config_.message) : ejm_pgn(config_.message))) return;
    if (config_.source_address >= 0 && j1939_source_address(id29) != config_.source_address) return;
    JoystickMessage m;
    if (!(bjm ? decode_bjm(d, len, m) : decode_ejm(d, len, m))) {
      ++status_.rejected;
      status_.last_fault = "J1939 joystick frame shorter than 8 bytes";
      return;
    }
    bool bad = false;
    for (const auto& a : config_.mapping.axes) {
      const auto& ax = m.axes[static_cast<std::size_t>(a.source)];
      if (ax.state != FieldState::ok) {
        bad = true;
        status_.last_fault = ax.state == FieldState::error ? "joystick axis reports an error (1022)"
                             : ax.state == FieldState::not_available
                                 ? "joystick axis not available (1023)"
                                 : "joystick axis: inconsistent direction bits";
      }
    }
    for (const auto& b : config_.mapping.buttons) {
      if (m.button_state[static_cast<std::size_t>(b.source - 1)] != FieldState::ok) {
        bad = true;
        status_.last_fault = "joystick button reports an error or not available";
      }
    }
    if (bad) {
      ++status_.rejected;
      status_.fault = true;
      value_fault_ = true;  // neutral now, not after the timeout: the device says it is broken
      return;
    }
    for (int i = 0; i < m.num_axes; ++i)
      axis_raw_[static_cast<std::size_t>(i)] = m.axes[static_cast<std::size_t>(i)].position;
    for (int n = 1; n <= 12; ++n)
      button_raw_[static_cast<std::size_t>(n)] = m.pressed[static_cast<std::size_t>(n - 1)];
    ids_[0].last_s = now_s;
    value_fault_ = false;
    ++status_.frames;
    return;
  }

  // Generic layout: every signal carried by this identifier.
  IdSlot* slot = nullptr;
  for (auto& s : ids_) {
    if (s.can_id == (id & (CAN_EFF_FLAG | CAN_EFF_MASK))) slot = &s;
  }
  if (slot == nullptr) return;
  bool bad = false, too_short = false;
  const auto decode_list = [&](const std::vector<CanSignal>& list, auto&& store) {
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (flagged_id(list[i]) != slot->can_id) continue;
      double v = 0.0;
      if (!decode_bitfield(list[i].field, d, len, v)) {
        too_short = true;
      } else if (v < list[i].valid_min || v > list[i].valid_max) {
        bad = true;
      } else {
        store(i, v);
      }
    }
  };
  decode_list(config_.axis_signals, [&](std::size_t i, double v) { axis_raw_[i] = v; });
  decode_list(config_.button_signals, [&](std::size_t i, double v) { button_raw_[i] = v != 0.0; });
  if (too_short || bad) {
    ++status_.rejected;
    status_.last_fault =
        too_short ? "CAN frame too short for its signals" : "CAN signal outside its valid range";
    if (bad) {
      status_.fault = true;
      value_fault_ = true;
    }
    return;
  }
  slot->last_s = now_s;
  value_fault_ = false;
  ++status_.frames;
}

const SourceStatus& CanSource::poll(double now_s, OperatorInputs& out) noexcept {
  if (fd_ < 0 && now_s >= next_open_s_) try_open(now_s);
  for (int i = 0; fd_ >= 0 && i < kMaxFramesPerPoll; ++i) {
    Frame f;
    const ssize_t n = ::recv(fd_, f.bytes, sizeof f.bytes, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN) break;  // == EWOULDBLOCK on Linux
      if (errno == EINTR) continue;
      if (errno == ENETDOWN) {
        lose("CAN interface down (ENETDOWN)", now_s, false);
        break;
      }
      lose(errno == ENODEV || errno == ENXIO ? "CAN interface gone (ENODEV)" : "CAN read error", now_s, true);
      break;
    }
    if (n == 0) {
      lose("CAN socket closed by the peer", now_s, true);
      break;
    }
    const bool classic = n == static_cast<ssize_t>(CAN_MTU);
    if (!classic && n != static_cast<ssize_t>(CANFD_MTU)) {
      ++status_.rejected;
      status_.last_fault = "garbage: a read of neither CAN nor CAN FD frame size";
      continue;
    }
    if (!classic && !config_.fd) {
      ++status_.rejected;
      status_.last_fault = "CAN FD frame on a source configured for classic CAN";
      continue;
    }
    if (f.cf.len > (classic ? CAN_MAX_DLEN : CANFD_MAX_DLEN)) {
      ++status_.rejected;
      status_.last_fault = "garbage: CAN frame length field out of range";
      continue;
    }
    handle_frame(f, now_s);
  }

  bool fresh = fd_ >= 0;
  for (const auto& slot : ids_)
    fresh = fresh && slot.last_s >= 0.0 && now_s - slot.last_s <= config_.timeout_s;
  if (fd_ >= 0 && !fresh && !value_fault_) {
    if (first_poll_s_ < 0.0) first_poll_s_ = now_s;
    const bool never_came =
        !was_valid_ && !startup_timeout_counted_ && now_s - first_poll_s_ > config_.timeout_s;
    if (was_valid_ || never_came) {
      ++status_.timeouts;
      status_.fault = true;
      status_.last_fault =
          was_valid_ ? "CAN timeout: no valid frame within timeout_s" : "CAN: no frame since open";
      startup_timeout_counted_ = true;
    }
  }
  if (fresh && !value_fault_) {
    mapper_.write(
        out, now_s,
        [this](std::size_t i) {
          return axis_raw_[static_cast<std::size_t>(mapper_.mapping().axes[i].source)];
        },
        [this](std::size_t i) {
          return button_raw_[static_cast<std::size_t>(mapper_.mapping().buttons[i].source)] != 0;
        });
    out.valid = true;
    status_.connected = true;
    status_.fault = false;
    was_valid_ = true;
    startup_timeout_counted_ = true;  // frames came: later gaps are ordinary timeouts
  } else {
    mapper_.neutral(out);
    out.valid = false;
    was_valid_ = false;
  }
  return status_;
}

}  // namespace vmsim::hal::can
