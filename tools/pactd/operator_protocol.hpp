// The operator's line protocol (docs/runtime.md): one command per line, one reply line each.
//   start | stop | reset | estop | shutdown   ->  "ok <command> tick=<n>" or "error <command>: ..."
//   status                                    ->  "ok status key=value ..."
// Parsing is a pure function, so the socket server and the tests share it.
#pragma once

#include <string_view>

#include "runtime/operator_command.hpp"

namespace pact::daemon {

using firmware::OperatorCommand;
using firmware::OperatorResult;

enum class OperatorRequest : std::uint8_t { kInvalid, kCommand, kStatus, kHelp };

inline OperatorRequest parse_operator_line(std::string_view line, OperatorCommand& command) {
  while (!line.empty() && (line.back() == '\n' || line.back() == '\r' || line.back() == ' ')) {
    line.remove_suffix(1);
  }
  while (!line.empty() && line.front() == ' ') line.remove_prefix(1);
  struct Entry {
    std::string_view word;
    OperatorCommand command;
  };
  static constexpr Entry kCommands[] = {{"start", OperatorCommand::kStart},
                                        {"stop", OperatorCommand::kStop},
                                        {"reset", OperatorCommand::kReset},
                                        {"estop", OperatorCommand::kEStop},
                                        {"shutdown", OperatorCommand::kShutdown}};
  for (const Entry& e : kCommands) {
    if (line == e.word) {
      command = e.command;
      return OperatorRequest::kCommand;
    }
  }
  if (line == "status") return OperatorRequest::kStatus;
  if (line == "help") return OperatorRequest::kHelp;
  return OperatorRequest::kInvalid;
}

inline const char* to_string(OperatorCommand c) {
  switch (c) {
    case OperatorCommand::kStart:
      return "start";
    case OperatorCommand::kStop:
      return "stop";
    case OperatorCommand::kReset:
      return "reset";
    case OperatorCommand::kEStop:
      return "estop";
    case OperatorCommand::kShutdown:
      return "shutdown";
    case OperatorCommand::kNone:
      break;
  }
  return "none";
}

inline const char* to_string(OperatorResult r) {
  switch (r) {
    case OperatorResult::kDone:
      return "done";
    case OperatorResult::kRefusedFaultLatched:
      return "a fault is latched; send reset";
    case OperatorResult::kFailed:
      return "the sensors are not usable; still in the safe state";
    case OperatorResult::kPending:
      break;
  }
  return "pending";
}

}  // namespace pact::daemon
