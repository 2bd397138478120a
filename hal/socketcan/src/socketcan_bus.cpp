#include "pact/socketcan/socketcan_bus.hpp"

#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace pact::socketcan {

bool SocketCanBus::open(const std::string& interface, std::string& error, int rcvbuf_bytes) {
  close();
  auto fail = [&](const char* step) {
    error = interface + ": " + step + ": " + std::strerror(errno);
    close();
    return false;
  };
  if (interface.empty() || interface.size() >= IFNAMSIZ) {
    error = "'" + interface + "': not a network interface name";
    return false;
  }
  fd_ = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd_ < 0) return fail("socket(PF_CAN, SOCK_RAW, CAN_RAW) (is the can-raw module loaded?)");
  // Only standard (11-bit) data frames: extended and remote frames are not pact's.
  const can_filter filter{0, CAN_EFF_FLAG | CAN_RTR_FLAG};
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_FILTER, &filter, sizeof(filter)) != 0) {
    return fail("CAN_RAW_FILTER");
  }
  const can_err_mask_t err_mask = CAN_ERR_BUSOFF | CAN_ERR_CRTL | CAN_ERR_RESTARTED;
  if (::setsockopt(fd_, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof(err_mask)) != 0) {
    return fail("CAN_RAW_ERR_FILTER");
  }
  if (rcvbuf_bytes > 0 &&
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &rcvbuf_bytes, sizeof(rcvbuf_bytes)) != 0 &&
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &rcvbuf_bytes, sizeof(rcvbuf_bytes)) != 0) {
    return fail("SO_RCVBUF");
  }
  ifreq ifr{};
  std::memcpy(ifr.ifr_name, interface.c_str(), interface.size() + 1);
  if (::ioctl(fd_, SIOCGIFINDEX, &ifr) != 0) return fail("no such interface");
  sockaddr_can addr{};
  addr.can_family = AF_CAN;
  addr.can_ifindex = ifr.ifr_ifindex;
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) return fail("bind");
  interface_ = interface;
  return true;
}

void SocketCanBus::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

int SocketCanBus::receive(int max_frames) noexcept {
  int frames = 0;
  can_frame f;
  for (int i = 0; i < max_frames; ++i) {
    const ssize_t n = ::read(fd_, &f, sizeof(f));
    if (n != static_cast<ssize_t>(sizeof(f))) break;  // EAGAIN: nothing more (or a short read)
    if (f.can_id & CAN_ERR_FLAG) {
      on_error_frame(f.can_id, f.data);
      continue;
    }
    ++counters_.received;
    if (rx_count_ == kRxCapacity) {
      ++counters_.dropped;
      continue;
    }
    CanFrame& slot = rx_[(rx_head_ + rx_count_) % kRxCapacity];
    slot.id = f.can_id & CAN_SFF_MASK;
    slot.dlc = f.len;
    std::memcpy(slot.data.data(), f.data, 8);
    ++rx_count_;
    ++frames;
  }
  return frames;
}

bool SocketCanBus::pop(CanFrame& out) noexcept {
  if (rx_count_ == 0) return false;
  out = rx_[rx_head_];
  rx_head_ = (rx_head_ + 1) % kRxCapacity;
  --rx_count_;
  return true;
}

bool SocketCanBus::queue(const CanFrame& frame, std::int64_t deadline_ns) noexcept {
  if (tx_count_ == kTxCapacity) {
    ++counters_.late;  // could never be sent in time
    return false;
  }
  tx_[tx_count_++] = {frame, deadline_ns};
  return true;
}

int SocketCanBus::flush(std::int64_t now_ns) noexcept {
  int sent = 0;
  for (int i = 0; i < tx_count_; ++i) {
    if (tx_[i].deadline_ns < now_ns) {
      ++counters_.late;
      continue;
    }
    sent += send(tx_[i].frame) ? 1 : 0;
  }
  tx_count_ = 0;
  return sent;
}

bool SocketCanBus::send(const CanFrame& frame) noexcept {
  can_frame f{};
  f.can_id = frame.id & CAN_SFF_MASK;
  f.len = frame.dlc > 8 ? 8 : frame.dlc;
  std::memcpy(f.data, frame.data.data(), 8);
  const ssize_t n = ::write(fd_, &f, sizeof(f));
  if (n == static_cast<ssize_t>(sizeof(f))) {
    ++counters_.sent;
    return true;
  }
  if (n < 0 && errno == ENOBUFS) ++counters_.enobufs;
  return false;
}

bool SocketCanBus::inject_error_frame(std::uint32_t error_class) noexcept {
  can_frame f{};
  f.can_id = CAN_ERR_FLAG | (error_class & CAN_ERR_MASK);
  f.len = CAN_ERR_DLC;
  return ::write(fd_, &f, sizeof(f)) == static_cast<ssize_t>(sizeof(f));
}

void SocketCanBus::on_error_frame(std::uint32_t can_id, const std::uint8_t* data) noexcept {
  ++counters_.error_frames;
  if (can_id & CAN_ERR_BUSOFF) {
    ++counters_.bus_off;
    health_ = BusHealth::kBusOff;
  }
  if ((can_id & CAN_ERR_CRTL) && (data[1] & (CAN_ERR_CRTL_RX_PASSIVE | CAN_ERR_CRTL_TX_PASSIVE)) &&
      health_ != BusHealth::kBusOff) {
    ++counters_.error_passive;
    health_ = BusHealth::kErrorPassive;
  }
  if (can_id & CAN_ERR_RESTARTED) {
    ++counters_.restarted;
    health_ = BusHealth::kErrorActive;
  }
}

}  // namespace pact::socketcan
