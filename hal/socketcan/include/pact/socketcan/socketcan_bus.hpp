// One CAN bus through a SocketCAN CAN_RAW socket: non-blocking, filtered to pact's COB-IDs,
// with error frames (bus-off, error passive, restarted) through CAN_RAW_ERR_FILTER. Received
// frames go into a fixed-capacity ring; frames to send are queued with a deadline and a frame
// whose deadline has passed is dropped, never sent late. Counters per bus. Nothing allocates
// after open(); receive() and flush() make only read/write system calls on the socket.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "pact/socketcan/can_frame.hpp"

namespace pact::socketcan {

struct BusCounters {
  std::uint64_t sent = 0;
  std::uint64_t received = 0;
  std::uint64_t dropped = 0;    // received while the RX ring was full
  std::uint64_t malformed = 0;  // counted by the protocol layer (decode refused the frame)
  std::uint64_t late = 0;       // TX frames dropped because their deadline had passed
  std::uint64_t enobufs = 0;    // the kernel's TX queue was full: frame not sent
  std::uint64_t error_frames = 0;
  std::uint64_t bus_off = 0;
  std::uint64_t error_passive = 0;
  std::uint64_t restarted = 0;
};

enum class BusHealth : std::uint8_t { kErrorActive, kErrorPassive, kBusOff };

class SocketCanBus {
 public:
  static constexpr int kRxCapacity = 256;
  static constexpr int kTxCapacity = 128;

  SocketCanBus() = default;
  ~SocketCanBus() { close(); }
  SocketCanBus(const SocketCanBus&) = delete;
  SocketCanBus& operator=(const SocketCanBus&) = delete;

  // Opens and binds `interface` (at init). rcvbuf_bytes > 0 raises the socket's receive buffer
  // (SO_RCVBUFFORCE as root, else SO_RCVBUF): vcan never blocks a writer, so a burst
  // overflows a small buffer. False with `error` naming the interface and the failed step.
  bool open(const std::string& interface, std::string& error, int rcvbuf_bytes = 0);
  void close() noexcept;
  bool is_open() const noexcept { return fd_ >= 0; }
  // The socket, for poll() by callers that wait for traffic instead of spinning.
  int fd() const noexcept { return fd_; }
  const std::string& interface() const noexcept { return interface_; }

  // Reads what the socket holds (at most max_frames) into the RX ring; error frames update the
  // health and counters instead. Returns the data frames read.
  int receive(int max_frames = kRxCapacity) noexcept;
  bool pop(CanFrame& out) noexcept;
  // The received frames not popped yet, oldest first (i < rx_count()).
  int rx_count() const noexcept { return rx_count_; }
  const CanFrame& rx_at(int i) const noexcept { return rx_[(rx_head_ + i) % kRxCapacity]; }

  // Queues a frame that must be on the bus by deadline_ns (on the caller's clock).
  bool queue(const CanFrame& frame, std::int64_t deadline_ns) noexcept;
  // Sends queued frames in order; drops those already past their deadline. Returns frames sent.
  int flush(std::int64_t now_ns) noexcept;

  // Sends one frame now (bring-up tools, the emulator). False if the kernel refused it.
  bool send(const CanFrame& frame) noexcept;
  // The board emulator's fault injection: an error frame of this class (CAN_ERR_BUSOFF,
  // CAN_ERR_RESTARTED, ...) as a controller would report it. Not used by the firmware.
  bool inject_error_frame(std::uint32_t error_class) noexcept;

  BusHealth health() const noexcept { return health_; }
  // After a restart the bus is error-active again (the firmware still needs a reset to enable).
  void clear_health() noexcept { health_ = BusHealth::kErrorActive; }
  BusCounters& counters() noexcept { return counters_; }
  const BusCounters& counters() const noexcept { return counters_; }

 private:
  void on_error_frame(std::uint32_t can_id, const std::uint8_t* data) noexcept;

  int fd_ = -1;
  std::string interface_;
  std::array<CanFrame, kRxCapacity> rx_{};
  int rx_head_ = 0, rx_count_ = 0;
  struct Pending {
    CanFrame frame;
    std::int64_t deadline_ns;
  };
  std::array<Pending, kTxCapacity> tx_{};
  int tx_count_ = 0;
  BusHealth health_ = BusHealth::kErrorActive;
  BusCounters counters_;
};

}  // namespace pact::socketcan
