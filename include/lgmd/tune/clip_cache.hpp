// Decoded clips kept in memory, and the detector run over them: decode once, evaluate many parameter sets.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lgmd/core/params.hpp"
#include "lgmd/eval/manifest.hpp"
#include "lgmd/eval/metrics.hpp"
#include "lgmd/io/frame_source.hpp"
#include "lgmd/tune/objective.hpp"

namespace lgmd::tune {

/// One clip's frames, packed gray, all of one size.
struct CachedClip {
  eval::Clip clip;
  Size size{};
  double fps = 0.0;
  int frames = 0;
  std::vector<std::uint8_t> pixels;  ///< frames * width * height bytes
  std::string error;                 ///< non-empty if the clip could not be read (it is then left out)
};

/// Decodes every clip (in parallel on `jobs` threads) with `open` (e.g. resize to 99x72).
std::vector<CachedClip> cache_clips(const std::vector<eval::Clip>& clips, const io::OpenOptions& open, unsigned jobs);

/// The detector's outcome on one cached clip.
struct ClipOutcome {
  eval::ClipResult result;
  /// Spike margin in [-1, 1]: the largest, over frames up to the contact frame (all frames when unknown),
  /// of the smallest (100 kappa - T_s) / 100 over the n_sp frames ending there (-1 for a frame with an FFI
  /// alarm). The clip alarms when it is >= 0, so it says how far a parameter set is from changing the outcome.
  double margin = -1.0;
};

/// Runs a fresh detector with `params` over `clip`. Throws io::InputError if the detector refuses them.
ClipOutcome run_cached(const CachedClip& clip, const Params& params);

/// Runs every parameter set on every clip of `subset` (indices into `clips`), spreading the
/// (set, clip) pairs over `jobs` threads. Result [set][k] is clip subset[k]; independent of `jobs`.
std::vector<std::vector<ClipOutcome>> run_population(const std::vector<CachedClip>& clips,
                                                     std::span<const std::size_t> subset, std::span<const Params> sets,
                                                     unsigned jobs);

/// Summary and margin of one set's outcomes.
Metrics metrics_of(std::span<const ClipOutcome> outcomes);

}  // namespace lgmd::tune
