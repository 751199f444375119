#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "hal/can/j1939.h"
#include "hal/mapping.h"
#include "hal/operator.h"

/// A CAN joystick over SocketCAN (raw CAN or CAN FD): J1939 BJM/EJM or a generic frame layout.
namespace vmsim::hal::can {

/// A signal of the generic layout: which frame, which bits.
struct CanSignal {
  std::uint32_t id = 0;   ///< 11- or 29-bit identifier (without flags)
  bool extended = false;  ///< 29-bit identifier
  BitField field;
  /// Raw physical values outside [valid_min, valid_max] reject the frame (error codes of the device).
  double valid_min = -1e300;
  double valid_max = 1e300;
};

enum class Protocol : std::uint8_t { j1939_bjm, j1939_ejm, generic };

struct CanSourceConfig {
  std::string name = "can";
  std::string interface = "can0";
  bool fd = false;  ///< also accept CAN FD frames (interface MTU 72)
  Protocol protocol = Protocol::j1939_bjm;
  int message = 1;                 ///< BJM/EJM 1..3
  int source_address = -1;         ///< J1939 source address to accept; -1: any
  double timeout_s = 0.1;          ///< [s] no valid frame for this long: neutral and a fault
  double reopen_interval_s = 0.5;  ///< [s] between attempts to reopen a vanished interface
  /// Generic layout: the signals that axes and buttons refer to by index.
  std::vector<CanSignal> axis_signals;
  std::vector<CanSignal> button_signals;
  /// J1939: axes[i].source is the field (0 X, 1 Y, 2 theta), buttons[i].source the button number
  /// 1..12. Generic: the index into axis_signals / button_signals.
  SourceMapping mapping;
};

/// Opens the socket the source reads; returns an fd (non-blocking) or -1 with *error set to a
/// static string. The default opens SocketCAN; tests pass socketpair ends.
using SocketOpener = std::function<int(const char** error)>;

/// Opens a raw CAN socket bound to `interface`, non-blocking, with kernel filters for the
/// configured identifiers and every error class enabled. Returns -1 with *error on failure.
int open_can_socket(const CanSourceConfig& c, const char** error) noexcept;

/// The source. poll() drains every pending frame (recv with MSG_DONTWAIT until EAGAIN), holds the
/// last valid sample, and goes neutral with a fault on timeout, on a frame with error or
/// not-available values in a mapped field, on ENETDOWN, and when the interface vanishes (ENODEV,
/// ENXIO, or end of file on a test socket); it then reopens at most every reopen_interval_s.
/// The arrival time of a frame is the poll's now_s, so virtual time works in tests.
class CanSource final : public OperatorSource {
 public:
  /// Throws std::invalid_argument naming the source when the mapping does not fit the protocol.
  explicit CanSource(CanSourceConfig config, SocketOpener opener = {});
  ~CanSource() override;
  CanSource(const CanSource&) = delete;
  CanSource& operator=(const CanSource&) = delete;

  std::string_view name() const noexcept override { return config_.name; }
  bool open() override;
  const SourceStatus& poll(double now_s, OperatorInputs& out) noexcept override;
  const SourceStatus& status() const noexcept override { return status_; }
  void close() noexcept override;
  ChannelSet channels() const noexcept override { return mapper_.channels(); }

  const CanSourceConfig& config() const noexcept { return config_; }

 private:
  struct Frame;
  void handle_frame(const Frame& f, double now_s) noexcept;
  void lose(const char* why, double now_s, bool close_socket) noexcept;
  bool try_open(double now_s) noexcept;

  CanSourceConfig config_;
  SocketOpener opener_;
  Mapper mapper_;
  int fd_ = -1;
  bool ever_opened_ = false;
  double next_open_s_ = 0.0;
  SourceStatus status_;
  // Latest raw values (axis positions or generic physical values; button states).
  std::vector<double> axis_raw_;
  std::vector<std::uint8_t> button_raw_;
  // Distinct identifiers the source needs, each with the time of its last valid frame.
  struct IdSlot {
    std::uint32_t can_id = 0;  ///< with CAN_EFF_FLAG for 29-bit
    double last_s = -1.0;
  };
  std::vector<IdSlot> ids_;
  bool value_fault_ = false;  ///< the last frame carried error/not-available values
  bool was_valid_ = false;
  double first_poll_s_ = -1.0;  ///< first poll after (re)opening, for "no frame since open"
  bool startup_timeout_counted_ = false;
};

}  // namespace vmsim::hal::can
