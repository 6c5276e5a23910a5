// The lateral-inhibition weights w_I of model.md step 3 (0.25 / distance, centre 0).
#pragma once

namespace lgmd::detail {

// 0.25 * {1/sqrt8, 1/sqrt5, 1/2, 1/sqrt2, 1}: the kernel's five distinct values.
inline constexpr float kWCorner = 0.0883883476483184f;  // |i| = |j| = 2
inline constexpr float kWKnight = 0.1118033988749895f;  // {|i|, |j|} = {1, 2}
inline constexpr float kWFar = 0.125f;                  // distance 2 on an axis
inline constexpr float kWDiag = 0.1767766952966369f;    // |i| = |j| = 1
inline constexpr float kWNear = 0.25f;                  // distance 1 on an axis

/// w_I(i, j) for i, j in -2..2, indexed [j + 2][i + 2].
inline constexpr float kInhibition[5][5] = {
    {kWCorner, kWKnight, kWFar, kWKnight, kWCorner},
    {kWKnight, kWDiag, kWNear, kWDiag, kWKnight},
    {kWFar, kWNear, 0.0f, kWNear, kWFar},
    {kWKnight, kWDiag, kWNear, kWDiag, kWKnight},
    {kWCorner, kWKnight, kWFar, kWKnight, kWCorner},
};

}  // namespace lgmd::detail
