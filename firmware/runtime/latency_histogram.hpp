// A fixed-bin histogram of durations (wake-up latency, compute time) with percentiles: constant
// size, O(1) insert, nothing allocated. Bins are 1 us wide up to kBins us; anything longer is
// counted in the last bin and in the exact maximum.
#pragma once

#include <algorithm>
#include <array>
#include <cstdint>

namespace pact::firmware {

class LatencyHistogram {
 public:
  static constexpr int kBins = 2000;  // 1 us bins: 0 .. 2 ms
  static constexpr std::int64_t kBinWidth_ns = 1000;

  void add(std::int64_t duration_ns) noexcept {
    const std::int64_t d = std::max<std::int64_t>(duration_ns, 0);
    const std::int64_t bin = std::min<std::int64_t>(d / kBinWidth_ns, kBins - 1);
    ++bins_[static_cast<std::size_t>(bin)];
    ++count_;
    sum_ns_ += d;
    max_ns_ = std::max(max_ns_, d);
    min_ns_ = count_ == 1 ? d : std::min(min_ns_, d);
  }

  void clear() noexcept { *this = LatencyHistogram{}; }

  std::uint64_t count() const noexcept { return count_; }
  std::int64_t max_ns() const noexcept { return max_ns_; }
  std::int64_t min_ns() const noexcept { return min_ns_; }
  double mean_ns() const noexcept {
    return count_ ? static_cast<double>(sum_ns_) / static_cast<double>(count_) : 0.0;
  }
  // The upper edge of the bin holding quantile q (0..1), in ns; the maximum for the last bin.
  std::int64_t percentile_ns(double q) const noexcept {
    if (count_ == 0) return 0;
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1)) + 1;
    std::uint64_t seen = 0;
    for (int b = 0; b < kBins; ++b) {
      seen += bins_[static_cast<std::size_t>(b)];
      if (seen >= rank) {
        return b == kBins - 1 ? max_ns_ : std::min<std::int64_t>((b + 1) * kBinWidth_ns, max_ns_);
      }
    }
    return max_ns_;
  }
  std::uint64_t bin(int b) const noexcept { return bins_[static_cast<std::size_t>(b)]; }

 private:
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t sum_ns_ = 0;
  std::int64_t max_ns_ = 0;
  std::int64_t min_ns_ = 0;
};

}  // namespace pact::firmware
