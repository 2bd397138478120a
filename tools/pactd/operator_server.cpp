#include "operator_server.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "fault_names.hpp"
#include "operator_protocol.hpp"

namespace pact::daemon {

namespace {

constexpr auto kReplyTimeout = std::chrono::seconds(2);  // the loop takes a request within a tick

bool make_address(const std::string& path, sockaddr_un& addr, std::string& error) {
  addr = {};
  addr.sun_family = AF_UNIX;
  if (path.empty() || path.size() >= sizeof(addr.sun_path)) {
    error = "operator socket path '" + path + "' is empty or longer than " +
            std::to_string(sizeof(addr.sun_path) - 1) + " bytes";
    return false;
  }
  std::memcpy(addr.sun_path, path.c_str(), path.size() + 1);
  return true;
}

bool send_all(int fd, const std::string& s) {
  std::size_t sent = 0;
  while (sent < s.size()) {
    const ssize_t n = ::send(fd, s.data() + sent, s.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

bool OperatorServer::start(const std::string& path, std::string& error) {
  sockaddr_un addr;
  if (!make_address(path, addr, error)) return false;
  listen_fd_ = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) {
    error = std::string("socket(AF_UNIX): ") + std::strerror(errno);
    return false;
  }
  ::unlink(path.c_str());  // a socket file left by an earlier run
  if (::bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 ||
      ::listen(listen_fd_, 4) != 0) {
    error = "operator socket " + path + ": " + std::strerror(errno);
    ::close(listen_fd_);
    listen_fd_ = -1;
    return false;
  }
  path_ = path;
  running_ = true;
  thread_ = std::thread([this] { serve(); });
  return true;
}

void OperatorServer::stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
  ::close(listen_fd_);
  listen_fd_ = -1;
  ::unlink(path_.c_str());
}

void OperatorServer::serve() {
  std::vector<pollfd> fds;
  std::vector<std::string> pending;  // partial lines, per client
  fds.push_back({listen_fd_, POLLIN, 0});
  pending.emplace_back();
  while (running_) {
    if (::poll(fds.data(), fds.size(), 50) < 0 && errno != EINTR) break;
    if (fds[0].revents & POLLIN) {
      const int c = ::accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
      if (c >= 0) {
        fds.push_back({c, POLLIN, 0});
        pending.emplace_back();
      }
    }
    for (std::size_t i = fds.size() - 1; i >= 1; --i) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buf[512];
      const ssize_t n = ::recv(fds[i].fd, buf, sizeof(buf), 0);
      bool open = n > 0;
      if (open) pending[i].append(buf, static_cast<std::size_t>(n));
      std::size_t eol;
      while (open && (eol = pending[i].find('\n')) != std::string::npos) {
        const std::string line = pending[i].substr(0, eol);
        pending[i].erase(0, eol + 1);
        open = send_all(fds[i].fd, handle(line) + "\n");
      }
      if (open && pending[i].size() > 4096) open = false;  // not a line protocol client
      if (!open) {
        ::close(fds[i].fd);
        fds.erase(fds.begin() + static_cast<std::ptrdiff_t>(i));
        pending.erase(pending.begin() + static_cast<std::ptrdiff_t>(i));
      }
    }
  }
  for (std::size_t i = 1; i < fds.size(); ++i) ::close(fds[i].fd);
}

std::string OperatorServer::handle(const std::string& line) {
  firmware::OperatorCommand command = firmware::OperatorCommand::kNone;
  switch (parse_operator_line(line, command)) {
    case OperatorRequest::kStatus:
      return status_line();
    case OperatorRequest::kHelp:
      return "ok help commands: start stop reset estop shutdown status help";
    case OperatorRequest::kInvalid:
      return "error unknown request '" + line + "' (try: help)";
    case OperatorRequest::kCommand:
      break;
  }
  const std::uint32_t seq = mailbox_.post(command);
  const auto deadline = std::chrono::steady_clock::now() + kReplyTimeout;
  std::uint64_t tick = 0;
  firmware::OperatorResult r = firmware::OperatorResult::kPending;
  while ((r = mailbox_.result(seq, &tick)) == firmware::OperatorResult::kPending) {
    if (std::chrono::steady_clock::now() > deadline) {
      return std::string("error ") + daemon::to_string(command) +
             ": the loop did not take the request within 2 s (is it running?)";
    }
    std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  if (r != firmware::OperatorResult::kDone) {
    return std::string("error ") + daemon::to_string(command) + ": " + daemon::to_string(r);
  }
  return std::string("ok ") + daemon::to_string(command) + " tick=" + std::to_string(tick);
}

std::string OperatorServer::status_line() {
  firmware::LoopStats s;
  while (stats_.pop(s)) {
    latest_ = s;
    have_stats_ = true;
  }
  if (!have_stats_) return "error status: the loop has not published statistics yet";
  const firmware::LoopStats& l = latest_;
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "ok status tick=%llu time_s=%.3f state=%u safe=%u faults=0x%x(%s) overruns=%llu "
                "missed=%llu consecutive_overruns=%u wake_latency_us(last,p99,max)=%.1f,%.1f,%.1f "
                "compute_us(p99,max)=%.1f,%.1f log_dropped=%llu",
                static_cast<unsigned long long>(l.tick), l.time_s, l.state, l.safe_state, l.faults,
                fault_names(l.faults).c_str(), static_cast<unsigned long long>(l.overruns),
                static_cast<unsigned long long>(l.missed_periods), l.consecutive_overruns,
                l.last_wake_latency_ns * 1e-3, l.p99_wake_latency_ns * 1e-3,
                l.max_wake_latency_ns * 1e-3, l.p99_compute_ns * 1e-3, l.max_compute_ns * 1e-3,
                static_cast<unsigned long long>(l.log_dropped));
  return buf;
}

bool operator_request(const std::string& path, const std::string& line, std::string& reply,
                      std::string& error) {
  sockaddr_un addr;
  if (!make_address(path, addr, error)) return false;
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0 || ::connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    error = "cannot connect to " + path + ": " + std::strerror(errno);
    if (fd >= 0) ::close(fd);
    return false;
  }
  bool ok = send_all(fd, line + "\n");
  reply.clear();
  char c;
  while (ok) {
    const ssize_t n = ::recv(fd, &c, 1, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ok = false;
      break;
    }
    if (c == '\n') break;
    reply.push_back(c);
  }
  ::close(fd);
  if (!ok) error = "the connection to " + path + " closed before a reply";
  return ok;
}

}  // namespace pact::daemon
