// The SocketCAN bus over a real kernel CAN stack (vcan0, see tests/vcan/run_vcan_tests.sh):
// frames arrive in order, only pact's kind of frame gets through the filter, injected error
// frames set the bus health, stale TX frames are dropped and never sent late, and an RX ring
// overflow is counted.
#include "pact/socketcan/socketcan_bus.hpp"

#include <gtest/gtest.h>
#include <linux/can.h>
#include <linux/can/error.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <thread>

namespace pact::socketcan {
namespace {

const char* kInterface = "vcan0";

// A raw socket that may send anything (extended ids, error frames): the test's hand on the bus.
class RawSocket {
 public:
  RawSocket() {
    fd_ = ::socket(PF_CAN, SOCK_RAW, CAN_RAW);
    ifreq ifr{};
    std::strcpy(ifr.ifr_name, kInterface);
    ::ioctl(fd_, SIOCGIFINDEX, &ifr);
    sockaddr_can a{};
    a.can_family = AF_CAN;
    a.can_ifindex = ifr.ifr_ifindex;
    ok_ = fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
  }
  ~RawSocket() { ::close(fd_); }
  bool ok() const { return ok_; }
  bool send(std::uint32_t can_id, std::uint8_t len, const std::uint8_t* data = nullptr) {
    can_frame f{};
    f.can_id = can_id;
    f.len = len;
    if (data) std::memcpy(f.data, data, len);
    return ::write(fd_, &f, sizeof(f)) == static_cast<ssize_t>(sizeof(f));
  }

 private:
  int fd_ = -1;
  bool ok_ = false;
};

void settle() {
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

class SocketCanBusTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(a_.open(kInterface, error)) << error;
    ASSERT_TRUE(b_.open(kInterface, error, 1 << 20)) << error;
  }
  SocketCanBus a_, b_;
};

TEST_F(SocketCanBusTest, FramesArriveInOrderWithTheirPayload) {
  for (std::uint8_t i = 0; i < 100; ++i) {
    CanFrame f{0x180 + 5, 8, {i, 1, 2, 3, 4, 5, 6, 7}};
    ASSERT_TRUE(a_.send(f));
  }
  settle();
  EXPECT_EQ(b_.receive(), 100);
  CanFrame f;
  for (std::uint8_t i = 0; i < 100; ++i) {
    ASSERT_TRUE(b_.pop(f));
    EXPECT_EQ(f.id, 0x185u);
    EXPECT_EQ(f.dlc, 8);
    EXPECT_EQ(f.data[0], i);
    EXPECT_EQ(f.data[7], 7);
  }
  EXPECT_FALSE(b_.pop(f));
  EXPECT_EQ(a_.counters().sent, 100u);
  EXPECT_EQ(b_.counters().received, 100u);
}

TEST_F(SocketCanBusTest, ExtendedAndRemoteFramesAreFilteredOut) {
  RawSocket raw;
  ASSERT_TRUE(raw.ok());
  ASSERT_TRUE(raw.send(0x1ABCDE | CAN_EFF_FLAG, 8));
  ASSERT_TRUE(raw.send(0x185 | CAN_RTR_FLAG, 0));
  ASSERT_TRUE(raw.send(0x185, 2));
  settle();
  EXPECT_EQ(b_.receive(), 1);
  CanFrame f;
  ASSERT_TRUE(b_.pop(f));
  EXPECT_EQ(f.id, 0x185u);
}

TEST_F(SocketCanBusTest, ErrorFramesSetTheBusHealth) {
  RawSocket raw;
  ASSERT_TRUE(raw.ok());
  const std::uint8_t passive[8] = {0, CAN_ERR_CRTL_RX_PASSIVE, 0, 0, 0, 0, 0, 0};
  ASSERT_TRUE(raw.send(CAN_ERR_FLAG | CAN_ERR_CRTL, CAN_ERR_DLC, passive));
  settle();
  b_.receive();
  EXPECT_EQ(b_.health(), BusHealth::kErrorPassive);
  ASSERT_TRUE(raw.send(CAN_ERR_FLAG | CAN_ERR_BUSOFF, CAN_ERR_DLC));
  settle();
  EXPECT_EQ(b_.receive(), 0) << "error frames are not data";
  EXPECT_EQ(b_.health(), BusHealth::kBusOff);
  EXPECT_EQ(b_.counters().bus_off, 1u);
  ASSERT_TRUE(raw.send(CAN_ERR_FLAG | CAN_ERR_RESTARTED, CAN_ERR_DLC));
  settle();
  b_.receive();
  EXPECT_EQ(b_.health(), BusHealth::kErrorActive);
  EXPECT_EQ(b_.counters().restarted, 1u);
  EXPECT_EQ(b_.counters().error_frames, 3u);
}

TEST_F(SocketCanBusTest, AStaleFrameIsDroppedNotSentLate) {
  CanFrame f{0x205, 8, {}};
  ASSERT_TRUE(a_.queue(f, 1'000));   // due at 1 us
  ASSERT_TRUE(a_.queue(f, 50'000));  // due at 50 us
  EXPECT_EQ(a_.flush(10'000), 1);    // now 10 us: the first is stale
  EXPECT_EQ(a_.counters().late, 1u);
  settle();
  EXPECT_EQ(b_.receive(), 1);
}

TEST_F(SocketCanBusTest, ARingOverflowIsCountedAndTheOldestKept) {
  for (int i = 0; i < SocketCanBus::kRxCapacity + 44; ++i) {
    CanFrame f{0x185, 1, {static_cast<std::uint8_t>(i)}};
    ASSERT_TRUE(a_.send(f));
  }
  settle();
  EXPECT_EQ(b_.receive(1000), SocketCanBus::kRxCapacity);
  EXPECT_EQ(b_.counters().dropped, 44u);
  CanFrame f;
  ASSERT_TRUE(b_.pop(f));
  EXPECT_EQ(f.data[0], 0);
}

TEST(SocketCanBusOpen, ANonexistentInterfaceIsNamed) {
  SocketCanBus bus;
  std::string error;
  EXPECT_FALSE(bus.open("vcan99", error));
  EXPECT_EQ(error.rfind("vcan99: no such interface", 0), 0u) << error;
}

}  // namespace
}  // namespace pact::socketcan
