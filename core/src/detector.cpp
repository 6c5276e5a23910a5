// The float path of the LGMD network: two passes per frame (fast_pass.cpp) that give the reference's records bit
// for bit (reference_detector.cpp), plus the layer maps on demand for visualisation.
//
// Workspace, in this order (each part 64-byte aligned):
//   luma      two 8-bit planes, L_{f-1} and the one that receives L_f, in the padded layout of FastLayout
//   p         two 16-bit planes, P_{f-1} and the one that receives E_f = P_f (next frame's P_{f-1})
//   product   during step(): S * Ce, a padded float plane; after a map accessor: the map G (n floats)
//   ranges    pass 1's row ranges of the product plane and their largest products
//   maps      during step(): pass 1's band buffers; after a map accessor: the maps P, P_{f-1}, I, S, Ce
#include "lgmd/core/detector.hpp"

#include <algorithm>
#include <cstdint>

#include "create_checks.hpp"
#include "fast_pass.hpp"
#include "record_logic.hpp"
#include "reference_layers.hpp"

namespace lgmd {

using detail::cells_of;

namespace {

constexpr std::size_t kAlignFloats = 16;  // 64 bytes

std::size_t align_floats(std::size_t floats) {
  return (floats + kAlignFloats - 1) / kAlignFloats * kAlignFloats;
}

// The parts of the workspace, in floats from its 64-byte aligned start.
struct WorkspaceParts {
  std::size_t luma_plane_bytes;
  std::size_t p_plane_bytes;
  std::size_t p_planes;
  std::size_t product;
  std::size_t ranges;
  std::size_t maps;
  std::size_t total;

  explicit WorkspaceParts(Size size) {
    const detail::FastLayout layout(size);
    const std::size_t n = cells_of(size);
    const auto bytes_to_floats = [](std::size_t bytes) { return align_floats((bytes + 3) / sizeof(float)); };
    luma_plane_bytes = bytes_to_floats(layout.plane_cells()) * sizeof(float);
    p_plane_bytes = bytes_to_floats(layout.plane_cells() * sizeof(std::int16_t)) * sizeof(float);
    p_planes = 2 * luma_plane_bytes / sizeof(float);
    product = p_planes + 2 * p_plane_bytes / sizeof(float);
    ranges = product + align_floats(std::max(layout.plane_cells(), n));
    maps = ranges + align_floats(static_cast<std::size_t>(layout.ranges()) * sizeof(detail::ProductRange));
    total = maps + std::max(5 * n, align_floats(layout.scratch_bytes() / sizeof(float) + 1));
  }
};

}  // namespace

std::size_t Detector::workspace_floats(Size size, const Params& params) {
  switch (params.model) {
    case Model::onoff:
    case Model::adaptive: return OnOffDetector::workspace_floats(size);
    case Model::dlgmd: return DlgmdDetector::workspace_floats(size);
    case Model::horn: return HornDetector::workspace_floats(size);
    case Model::lplc2: return Lplc2Detector::workspace_floats(size);
    case Model::paper: break;
  }
  return WorkspaceParts(size).total + kAlignFloats;  // room to align the start to 64 bytes
}

const char* Detector::instruction_set() {
  return detail::fast_path_instruction_set();
}

namespace {

// Wraps a model detector's create() into the Detector that runs it.
template <typename ModelDetector>
Expected<bool> create_model(const Expected<ModelDetector>& made, ModelDetector& slot) {
  if (!made) {
    return made.error();
  }
  slot = *made;
  return true;
}

}  // namespace

Expected<Detector> Detector::create(Size size, const Params& params, std::span<float> workspace) {
  if (Expected<bool> ok = detail::check_create(size, params, workspace.size(), workspace_floats(size, params),
                                               "is smaller than Detector::workspace_floats(size, params)");
      !ok) {
    return ok.error();
  }
  Detector detector;
  if (params.model != Model::paper) {
    detector.params_ = params;
    detector.size_ = size;
    Expected<bool> ok = true;
    switch (params.model) {
      case Model::onoff:
      case Model::adaptive: ok = create_model(OnOffDetector::create(size, params, workspace), detector.onoff_); break;
      case Model::dlgmd: ok = create_model(DlgmdDetector::create(size, params, workspace), detector.dlgmd_); break;
      case Model::horn: ok = create_model(HornDetector::create(size, params, workspace), detector.horn_); break;
      case Model::lplc2: ok = create_model(Lplc2Detector::create(size, params, workspace), detector.lplc2_); break;
      case Model::paper: break;
    }
    if (!ok) {
      return ok.error();
    }
    return detector;
  }
  detector.params_ = params;
  detector.size_ = size;
  const WorkspaceParts parts(size);
  const auto misalignment = reinterpret_cast<std::uintptr_t>(workspace.data()) / sizeof(float) % kAlignFloats;
  float* base = workspace.data() + (misalignment == 0 ? 0 : kAlignFloats - misalignment);
  // unsigned char may alias any storage.
  auto* bytes = reinterpret_cast<std::uint8_t*>(base);
  for (std::size_t k = 0; k < 2; ++k) {
    detector.luma_[k] = bytes + k * parts.luma_plane_bytes;
    // The 16-bit planes live in float storage that nothing else uses while they do.
    detector.p_planes_[k] =
        reinterpret_cast<std::int16_t*>(base + parts.p_planes) + k * (parts.p_plane_bytes / sizeof(std::int16_t));
  }
  detector.product_ = base + parts.product;
  detector.ranges_ = base + parts.ranges;
  detector.scratch_ = base + parts.maps;
  const std::size_t n = cells_of(size);
  for (int m = kP; m <= kCe; ++m) {
    detector.maps_[m] = base + parts.maps + static_cast<std::size_t>(m - kP) * n;
  }
  detector.maps_[kG] = detector.product_;
  detector.reset();
  return detector;
}

std::uint32_t Detector::frames() const {
  switch (params_.model) {
    case Model::onoff:
    case Model::adaptive: return onoff_.frames();
    case Model::dlgmd: return dlgmd_.frames();
    case Model::horn: return horn_.frames();
    case Model::lplc2: return lplc2_.frames();
    case Model::paper: break;
  }
  return frame_index_;
}

MapView Detector::model_map(int index) const {
  // The models' five maps stand where the paper's P, I, S, Ce and G do.
  const ModelLayer layer = index == kI    ? ModelLayer::i
                           : index == kS  ? ModelLayer::s
                           : index == kCe ? ModelLayer::ce
                           : index == kG  ? ModelLayer::g
                                          : ModelLayer::p;
  switch (params_.model) {
    case Model::dlgmd: return dlgmd_.map(layer);
    case Model::horn: return horn_.map(layer);
    case Model::lplc2: return lplc2_.map(layer);
    default: return onoff_.map(layer);
  }
}

void Detector::reset() {
  switch (params_.model) {
    case Model::onoff:
    case Model::adaptive: onoff_.reset(); return;
    case Model::dlgmd: dlgmd_.reset(); return;
    case Model::horn: horn_.reset(); return;
    case Model::lplc2: lplc2_.reset(); return;
    case Model::paper: break;
  }
  // Only the planes carry state between steps (and their padding must be 0); the product plane and pass 1's
  // buffers are written before they are read, and the maps are made from the planes when asked for, so they
  // are left as they are: a workspace fresh from the allocator is not touched where a step does not need it.
  const WorkspaceParts parts(size_);
  float* base = product_ - parts.product;  // the luma and P planes come before the product plane
  std::fill(base, product_, 0.0f);
  kept_ = FrameView{};
  frame_index_ = 0;
  decision_ = DecisionState{};
  abs_p_sum_ = 0;
  maps_current_ = false;  // all zero, from the zero planes
}

Expected<bool> Detector::set_params(const Params& params) {
  if (Expected<bool> ok = validate(params); !ok) {
    return ok;
  }
  if (params.model != params_.model) {
    return Error{"model", "cannot change while a detector runs; create a new detector"};
  }
  if (params.model != Model::paper) {
    Expected<bool> ok = params.model == Model::dlgmd   ? dlgmd_.set_params(params)
                        : params.model == Model::horn  ? horn_.set_params(params)
                        : params.model == Model::lplc2 ? lplc2_.set_params(params)
                                                       : onoff_.set_params(params);
    if (ok) {
      params_ = params;
    }
    return ok;
  }
  if (!maps_current_ && frame_index_ > 0) {
    materialise_maps();  // with the parameters the last step used (before any step, the maps are 0 with any)
  }
  params_ = params;
  return true;
}

Expected<Record> Detector::step(const FrameView& frame, FrameLifetime lifetime) {
  switch (params_.model) {
    case Model::onoff:
    case Model::adaptive: return onoff_.step(frame);
    case Model::dlgmd: return dlgmd_.step(frame);
    case Model::horn: return horn_.step(frame);
    case Model::lplc2: return lplc2_.step(frame);
    case Model::paper: break;
  }
  if (frame.data == nullptr) {
    return Error{"frame", "has no pixel data"};
  }
  if (frame.size != size_) {
    return Error{"frame", "size differs from the detector's"};
  }
  const std::size_t n = cells_of(size_);
  const detail::FastLayout layout(size_);
  maps_current_ = false;
  // Kept frames are read in rows of bytes; strided ones (YUYV) are copied as before.
  const bool keep = lifetime == FrameLifetime::until_next_step && frame.pixel_stride == 1;
  if (frame_index_ == 0) {
    // No predecessor: with L_{-1} = L_0, E_0 = P_0 = 0, and P_{-1} = 0 (the reset plane), as docs/model.md requires.
    kept_ = keep ? frame : FrameView{};
    if (!keep) {
      detail::copy_luma(layout, frame, luma_[0]);
    }
  }
  // L_{f-1}: the caller's frame of the last step, or the plane its copy went to.
  const bool in_plane = kept_.data == nullptr;
  const FrameView previous = in_plane ? FrameView{luma_[0] + layout.row(0), size_, layout.stride, 1} : kept_;
  auto* ranges = static_cast<detail::ProductRange*>(ranges_);
  const detail::FastFrame in{frame,
                             previous,
                             in_plane ? luma_[0] : nullptr,
                             keep ? nullptr : luma_[1],
                             p_planes_[0],
                             p_planes_[1],
                             product_,
                             ranges,
                             scratch_,
                             static_cast<float>(params_.W_I),
                             params_.s_rule,
                             static_cast<float>(params_.C_w),
                             static_cast<float>(params_.T_de)};
  const detail::FastSums sums = detail::fast_pass1(layout, in);
  const float omega = detail::omega_of(sums.max_abs_ce, params_);
  const double k =
      detail::fast_pass2(layout, product_, ranges, sums.ranges, 1.0f / omega, static_cast<float>(params_.T_de));
  // L_f becomes L_{f-1} (where the caller keeps it, or its copy) and P_f becomes P_{f-1}; the old planes receive
  // the next frame's.
  kept_ = keep ? frame : FrameView{};
  if (!keep) {
    std::swap(luma_[0], luma_[1]);
  }
  std::swap(p_planes_[0], p_planes_[1]);
  // P is integral, so this is exactly the reference's double sum of |P_{f-1}| / n.
  const double ffi = static_cast<double>(abs_p_sum_) / static_cast<double>(n);
  abs_p_sum_ = sums.abs_e;
  Record record = detail::finish_record(frame_index_, k, ffi, params_, n, decision_);
  detail::fast_halves(layout, product_, ranges, sums.ranges, 1.0f / omega, static_cast<float>(params_.T_de), k,
                      record.K_left, record.K_right);
  ++frame_index_;
  return record;
}

void Detector::materialise_maps() const {
  const std::size_t n = cells_of(size_);
  const detail::FastLayout layout(size_);
  // After step f: p_planes_[0] = P_f, p_planes_[1] = P_{f-1} (both 0 after frame 0).
  float* p = maps_[kP];
  float* p_prev = maps_[kPPrev];
  for (int y = 0; y < size_.height; ++y) {
    const std::ptrdiff_t at = layout.row(y);
    for (int x = 0; x < size_.width; ++x) {
      const std::size_t k =
          static_cast<std::size_t>(y) * static_cast<std::size_t>(size_.width) + static_cast<std::size_t>(x);
      p[k] = static_cast<float>(p_planes_[0][at + x]);
      p_prev[k] = static_cast<float>(p_planes_[1][at + x]);
    }
  }
  detail::reference_inhibition(p_prev, maps_[kI], size_);
  detail::reference_summation(p, maps_[kI], maps_[kS], n, static_cast<float>(params_.W_I), params_.s_rule);
  const float max_ce = detail::reference_grouping_coefficient(maps_[kS], maps_[kCe], size_);
  (void)detail::reference_grouping(maps_[kS], maps_[kCe], maps_[kG], n, detail::omega_of(max_ce, params_),
                                   static_cast<float>(params_.T_de));
  maps_current_ = true;
}

}  // namespace lgmd
