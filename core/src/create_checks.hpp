// The checks every detector's create() makes before it touches the workspace, with the same messages.
#pragma once

#include <cstddef>

#include "lgmd/core/detector.hpp"
#include "lgmd/core/error.hpp"
#include "lgmd/core/params.hpp"

namespace lgmd::detail {

/// The frame size is within [kMinFrameSide, kMaxFrameSide] on both sides.
inline Expected<bool> check_frame_size(Size size) {
  if (size.width < kMinFrameSide || size.height < kMinFrameSide) {
    return Error{"frame size", "must be at least 5 x 5"};
  }
  if (size.width > kMaxFrameSide || size.height > kMaxFrameSide) {
    return Error{"frame size", "must be at most 8192 x 8192"};
  }
  return true;
}

/// check_frame_size, the parameters (validate) and the workspace's size (`have` of `need` elements);
/// `too_small` names the size function in the message, a static string.
inline Expected<bool> check_create(Size size, const Params& params, std::size_t have, std::size_t need,
                                   const char* too_small) {
  if (Expected<bool> ok = check_frame_size(size); !ok) {
    return ok;
  }
  if (Expected<bool> ok = validate(params); !ok) {
    return ok;
  }
  if (have < need) {
    return Error{"workspace", too_small};
  }
  return true;
}

}  // namespace lgmd::detail
