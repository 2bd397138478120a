// libFuzzer target: any text as pactd's configuration. The parser must never crash, and when
// it refuses, its message must name the file.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "runtime_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  pact::daemon::RuntimeConfig c;
  pact::daemon::ConfigError e;
  if (!pact::daemon::parse_runtime_config(text, "fuzz.conf", c, e) &&
      e.message.rfind("fuzz.conf:", 0) != 0) {
    std::abort();
  }
  return 0;
}
