// The operator's Unix socket: a thread outside the real-time loop that accepts local
// connections, reads the line protocol (operator_protocol.hpp), posts commands to the
// loop's mailbox and waits for the loop to take them, and answers status queries from the
// statistics the loop publishes. Several clients may connect; requests are served in turn.
#pragma once

#include <atomic>
#include <string>
#include <thread>

#include "runtime/fixed_rate_loop.hpp"

namespace pact::daemon {

class OperatorServer {
 public:
  OperatorServer(firmware::OperatorMailbox& mailbox, firmware::StatsRing& stats)
      : mailbox_(mailbox), stats_(stats) {}
  ~OperatorServer() { stop(); }
  OperatorServer(const OperatorServer&) = delete;
  OperatorServer& operator=(const OperatorServer&) = delete;

  // Binds `path` (replacing a stale socket file) and starts serving. False with `error` set.
  bool start(const std::string& path, std::string& error);
  void stop();

  // The reply to one request line (also what the socket sends back, without the newline).
  std::string handle(const std::string& line);

 private:
  void serve();
  std::string status_line();

  firmware::OperatorMailbox& mailbox_;
  firmware::StatsRing& stats_;
  firmware::LoopStats latest_{};
  bool have_stats_ = false;
  std::string path_;
  int listen_fd_ = -1;
  std::atomic<bool> running_{false};
  std::thread thread_;
};

// Connects to the socket at `path`, sends `line`, returns the reply line (for tools and tests).
bool operator_request(const std::string& path, const std::string& line, std::string& reply,
                      std::string& error);

}  // namespace pact::daemon
