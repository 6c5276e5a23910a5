#include "lgmd/io/run_detector.hpp"

#include <string>
#include <vector>

namespace lgmd::io {

std::int64_t run_detector(FrameSource& source, const Params& params,
                          const std::function<void(const Record&)>& on_record) {
  const SourceInfo& info = source.info();
  std::vector<float> workspace(Detector::workspace_floats(info.size));
  Expected<Detector> made = Detector::create(info.size, params, workspace);
  if (!made) {
    char reason[160];
    format_error(made.error(), reason, sizeof reason);
    throw InputError(info.name + ": " + reason);
  }
  Detector& detector = *made;
  GrayImage image;
  std::int64_t frames = 0;
  while (source.read(image)) {
    Expected<Record> record = detector.step(image.view());
    if (!record) {
      char reason[160];
      format_error(record.error(), reason, sizeof reason);
      throw InputError(info.name + ": frame " + std::to_string(frames) + ": " + reason);
    }
    on_record(*record);
    ++frames;
  }
  return frames;
}

}  // namespace lgmd::io
