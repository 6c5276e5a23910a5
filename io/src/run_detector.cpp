#include "lgmd/io/run_detector.hpp"

#include <memory>
#include <span>
#include <string>
#include <vector>

#include "lgmd/core/integer_detector.hpp"

namespace lgmd::io {

namespace {

[[noreturn]] void fail(const std::string& prefix, const Error& error) {
  char reason[160];
  format_error(error, reason, sizeof reason);
  throw InputError(prefix + reason);
}

template <typename DetectorT>
class Live final : public LiveDetector {
 public:
  explicit Live(DetectorT& detector) : detector_(detector) {}
  [[nodiscard]] const Params& params() const override { return detector_.params(); }
  Expected<bool> set_params(const Params& params) override { return detector_.set_params(params); }
  [[nodiscard]] std::uint32_t frames() const override { return detector_.frames(); }

 private:
  DetectorT& detector_;
};

// The loop for either detector: they share create/step, differing only in their workspace's type.
template <typename DetectorT, typename Word, std::size_t (*kWords)(Size)>
std::int64_t run(FrameSource& source, const Params& params, const std::function<void(const Record&)>& on_record,
                 const BeforeFrame& before_frame) {
  const SourceInfo& info = source.info();
  // Not zeroed: the detector clears what it needs, and pages it never touches are never faulted in.
  const std::size_t words = kWords(info.size);
  const std::unique_ptr<Word[]> storage = std::make_unique_for_overwrite<Word[]>(words);
  Expected<DetectorT> made = DetectorT::create(info.size, params, std::span<Word>(storage.get(), words));
  if (!made) {
    fail(info.name + ": ", made.error());
  }
  DetectorT& detector = *made;
  Live<DetectorT> live(detector);
  FrameView frame;
  std::int64_t frames = 0;
  for (;;) {
    if (before_frame) {
      before_frame(live);  // before the read: a camera frame is then as fresh as it can be
    }
    if (!source.read_view(frame)) {
      break;
    }
    Expected<Record> record = detector.step(frame);
    if (!record) {
      fail(info.name + ": frame " + std::to_string(frames) + ": ", record.error());
    }
    on_record(*record);
    ++frames;
  }
  return frames;
}

}  // namespace

std::int64_t run_detector(FrameSource& source, const Params& params,
                          const std::function<void(const Record&)>& on_record, DetectorPath path,
                          const BeforeFrame& before_frame) {
  if (path == DetectorPath::integer) {
    return run<IntegerDetector, std::int32_t, &IntegerDetector::workspace_words>(source, params, on_record,
                                                                                 before_frame);
  }
  return run<Detector, float, &Detector::workspace_floats>(source, params, on_record, before_frame);
}

}  // namespace lgmd::io
