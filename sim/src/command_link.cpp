#include "lgmd/sim/command_link.hpp"

#include <array>

#ifdef LGMD_SIM_HAVE_LINK
#include "lgmd/link/decoder.hpp"
#include "lgmd/link/protocol.hpp"
#endif

namespace lgmd::sim {

namespace {

// Without the link library: the record itself waits out the latency.
class DirectChannel final : public CommandChannel {
 public:
  explicit DirectChannel(double latency) : latency_(latency) {}
  void send(double now, const lgmd::Record& record) override { queue_.push_back({now + latency_, record}); }
  bool receive(double now, lgmd::Record& out) override {
    if (queue_.empty() || queue_.front().first > now) return false;
    out = queue_.front().second;
    queue_.pop_front();
    return true;
  }
  [[nodiscard]] const char* kind() const override { return "direct"; }

 private:
  double latency_;
  std::deque<std::pair<double, lgmd::Record>> queue_;
};

#ifdef LGMD_SIM_HAVE_LINK
// The real detector frame: encoded to bytes on the detector side, decoded on the flight controller's.
class FrameChannel final : public CommandChannel {
 public:
  explicit FrameChannel(double latency) : latency_(latency) {}
  void send(double now, const lgmd::Record& record) override {
    std::array<std::uint8_t, link::kMaxFrame> bytes{};
    const std::size_t n = encoder_.encode(record, bytes);
    if (n == 0) {
      ++errors_;
      return;
    }
    queue_.push_back({now + latency_, std::vector<std::uint8_t>(bytes.begin(), bytes.begin() + n)});
  }
  bool receive(double now, lgmd::Record& out) override {
    while (!queue_.empty() && queue_.front().first <= now) {
      decoder_.feed(std::span<const std::uint8_t>(queue_.front().second), [this](const link::Frame& frame) {
        lgmd::Record r;
        if (link::parse(frame, r)) {
          decoded_.push_back(r);
        } else {
          ++errors_;
        }
      });
      queue_.pop_front();
    }
    if (decoded_.empty()) return false;
    out = decoded_.front();
    decoded_.pop_front();
    return true;
  }
  [[nodiscard]] std::uint32_t errors() const override { return errors_ + decoder_.stats().errors(); }
  [[nodiscard]] const char* kind() const override { return "frames"; }

 private:
  double latency_;
  link::Encoder encoder_;
  link::Decoder decoder_;
  std::deque<std::pair<double, std::vector<std::uint8_t>>> queue_;
  std::deque<lgmd::Record> decoded_;
  std::uint32_t errors_ = 0;
};
#endif

}  // namespace

std::unique_ptr<CommandChannel> make_command_channel(double latency_s) {
#ifdef LGMD_SIM_HAVE_LINK
  return std::make_unique<FrameChannel>(latency_s);
#else
  return std::make_unique<DirectChannel>(latency_s);
#endif
}

}  // namespace lgmd::sim
