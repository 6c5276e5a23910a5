// Fixed-point path of the LGMD network (docs/model.md). Per-cell work is integer only; per-frame
// scalars use IEEE basic operations only, so host and Cortex-M4 results are bit-identical.
#include "lgmd/core/integer_detector.hpp"

#include <bit>
#include <cstddef>
#include <cstring>
#include <limits>
#include <string_view>
#include <utility>

#include "create_checks.hpp"
#include "dsp.hpp"
#include "lgmd/core/decision.hpp"
#include "lgmd/core/detector.hpp"

#if LGMD_DSP_NATIVE
// The integer path's six hot row loops in Thumb-2 assembly (docs/firmware.md): GCC spills their running sums or
// surrounds them with remainder code. Each kernel takes its state from a struct (the layouts below, checked by
// static_asserts) or its arguments; those that carry values from column to column run two or four steps per loop, in
// which the carried registers swap roles, so no moves. The portable C++ beside each call (Ce9TwoRows, Ce9Row, h_row,
// s_row_cells, the P and vertical-sum loops) is the specification: the same integer sums.
extern "C" {
// Pass 1, rows y and y + 1: for each column x + 1 (pointers at its word), the four S, both column sums, both boxes
// at x, and top = max(top, box), bottom = min(bottom, box).
struct LgmdCe9PairState {
  const std::uint8_t* above;
  const std::uint8_t* up;
  const std::uint8_t* down;
  const std::uint8_t* below;
  std::int32_t steps;
  std::int32_t pair_up;  // column sums x - 1 and x of row y
  std::int32_t pair_down;
  std::int32_t col_up;  // column sum x of row y
  std::int32_t col_down;
  std::int32_t top;
  std::int32_t bottom;
};
void lgmd_m4_ce9_extremes_pair(LgmdCe9PairState* state);
// Pass 2, one row: for each column x + 1, the column sum, the box at x and g = S(x) * box, added to sum where
// g >= min_product (64-bit compare).
struct LgmdKeptRowState {
  const std::uint8_t* above;
  const std::uint8_t* mid;
  const std::uint8_t* below;
  std::int32_t steps;
  std::int32_t pair;
  std::int32_t col;
  std::int32_t s;  // S(x)
  std::uint32_t min_lo;
  std::int32_t min_hi;
  std::uint32_t sum_lo;
  std::int32_t sum_hi;
};
void lgmd_m4_kept_row(LgmdKeptRowState* state);
// The inhibition of one row (h_row): the aligned pairs of v1 and v2 at i - 2 and i are carried from the step before.
struct LgmdHRowState {
  const std::int16_t* r0;  // P_{f-1} of the row, at cell 0 (index 2)
  const std::int16_t* v1;
  const std::int16_t* v2;
  std::int32_t* h;
  std::int32_t pairs;
  std::uint32_t weights;  // kWeightPair
};
void lgmd_m4_h_row(const LgmdHRowState* state);
// The vertical sums of one row: v1 = rm1 + rp1, v2 = rm2 + rp2, four cells (two LDRD) a step; all rows word aligned.
struct LgmdVSumsState {
  const std::int16_t* rm1;
  const std::int16_t* rp1;
  const std::int16_t* rm2;
  const std::int16_t* rp2;
  std::int16_t* v1;
  std::int16_t* v2;
  std::int32_t quads;
};
void lgmd_m4_vsums(const LgmdVSumsState* state);
// s_row_cells for the literal rule in 32 bits: S = E << q, less (h * mult + half) >> shift where E != 0 and E, h have
// the same sign; returns the OR of S ^ (S >> 31) over the row.
struct LgmdSRowState {
  const std::uint8_t* in;
  const std::uint8_t* prev;
  const std::int32_t* h;
  std::uint8_t* s;  // cell 0's word at byte 1
  std::int32_t cells;
  std::int32_t q;
  std::int32_t mult;
  std::int32_t half;
  std::int32_t shift;
  std::int32_t stride;
};
std::int32_t lgmd_m4_s_row_literal(const LgmdSRowState* state);
// load_p_row's whole quads of cells: P into the ring slot (two STRD words a quad), returns their sum of |P| (USADA8).
std::uint32_t lgmd_m4_p_quads(const std::uint8_t* prev, const std::uint8_t* prev2, std::int16_t* slot,
                              std::int32_t quads);
}
static_assert(offsetof(LgmdCe9PairState, bottom) == 40 && sizeof(LgmdCe9PairState) == 44);
static_assert(offsetof(LgmdKeptRowState, min_lo) == 28 && offsetof(LgmdKeptRowState, sum_lo) == 36);
static_assert(offsetof(LgmdHRowState, pairs) == 16 && offsetof(LgmdHRowState, weights) == 20);
static_assert(offsetof(LgmdVSumsState, quads) == 24);
static_assert(offsetof(LgmdSRowState, shift) == 32 && offsetof(LgmdSRowState, stride) == 36);

asm(R"(
  .pushsection .text.lgmd_m4_ce9_extremes_pair,"ax",%progbits
  .syntax unified
  .thumb
  .p2align 2
  .global lgmd_m4_ce9_extremes_pair
  .hidden lgmd_m4_ce9_extremes_pair
  .type lgmd_m4_ce9_extremes_pair, %function
  .thumb_func
@ r1-r4 above/up/down/below, r5 steps left, r6/r7 pair up/down, r10 top, r11 bottom; \cu/\cd the column sums at x,
@ \x \y \z free. Leaves the column sums at x + 1 in \y (up) and \x (down); \cu, \cd and \z are free after.
  .macro CE9STEP cu, cd, x, y, z, tag
  ldr \x, [r2], #3
  ldr \y, [r3], #3
  asr \x, \x, #8
  add \x, \x, \y, asr #8
  ldr \y, [r1], #3
  add \y, \x, \y, asr #8
  ldr \z, [r4], #3
  add \x, \x, \z, asr #8
  add \z, r6, \y
  add r6, \cu, \y
  cmp \z, r10
  bgt .Lce9_t1\tag
.Lce9_b1\tag:
  cmp \z, r11
  blt .Lce9_m1\tag
.Lce9_b2\tag:
  add \z, r7, \x
  add r7, \cd, \x
  cmp \z, r10
  bgt .Lce9_t2\tag
.Lce9_b3\tag:
  cmp \z, r11
  blt .Lce9_m2\tag
.Lce9_b4\tag:
  .endm
  .macro CE9FIX z, tag
.Lce9_t1\tag:
  mov r10, \z
  b .Lce9_b1\tag
.Lce9_m1\tag:
  mov r11, \z
  b .Lce9_b2\tag
.Lce9_t2\tag:
  mov r10, \z
  b .Lce9_b3\tag
.Lce9_m2\tag:
  mov r11, \z
  b .Lce9_b4\tag
  .endm
lgmd_m4_ce9_extremes_pair:
  push {r0, r4-r11, lr}
  ldm r0, {r1-r11}
@ Four steps a loop, entered as in lgmd_m4_kept_row.
  ands r0, r5, #3
  add r5, r5, #3
  bic r5, r5, #3
  beq .Lce9_entry0
  cmp r0, #2
  beq .Lce9_entry2
  mov lr, r8
  mov r12, r9
  cmp r0, #1
  beq .Lce9_entry3
  b .Lce9_entry1
.Lce9_entry0:
  cmp r5, #0
  beq .Lce9_done
.Lce9_loop:
  CE9STEP r8, r9, r12, lr, r0, a
.Lce9_entry1:
  CE9STEP lr, r12, r9, r8, r0, b
.Lce9_entry2:
  CE9STEP r8, r9, r12, lr, r0, c
.Lce9_entry3:
  CE9STEP lr, r12, r9, r8, r0, d
  subs r5, r5, #4
  bne .Lce9_loop
.Lce9_done:
  ldr r0, [sp]
  add r0, r0, #20
  stm r0, {r6-r11}
  pop {r0, r4-r11, pc}
  CE9FIX r0, a
  CE9FIX r0, b
  CE9FIX r0, c
  CE9FIX r0, d
  .size lgmd_m4_ce9_extremes_pair, .-lgmd_m4_ce9_extremes_pair
  .popsection

  .pushsection .text.lgmd_m4_kept_row,"ax",%progbits
  .syntax unified
  .thumb
  .p2align 2
  .global lgmd_m4_kept_row
  .hidden lgmd_m4_kept_row
  .type lgmd_m4_kept_row, %function
  .thumb_func
@ r1-r3 above/mid/below, r4 steps left, r5 pair, r8/r9 min_product, r10/r11 sum; \col the column sum at x, \s S(x),
@ \t0 \t1 \t2 free. Leaves S(x + 1) in \t0 and the column sum at x + 1 in \t1; \col, \s and \t2 are free after.
  .macro KEPTSTEP col, s, t0, t1, t2, tag
  ldr \t0, [r2], #3
  ldr \t1, [r1], #3
  asr \t0, \t0, #8
  add \t1, \t0, \t1, asr #8
  ldr \t2, [r3], #3
  add \t1, \t1, \t2, asr #8
  add \t2, r5, \t1
  add r5, \col, \t1
  smull \s, \t2, \s, \t2
  cmp \s, r8
  sbcs \col, \t2, r9
  blt .Lkept_s\tag
  adds r10, r10, \s
  adc r11, r11, \t2
.Lkept_s\tag:
  .endm
lgmd_m4_kept_row:
  push {r0, r4-r11, lr}
  ldm r0, {r1-r11}
@ Four steps a loop: n steps enter the loop at step (4 - n % 4) % 4 with n rounded up to a multiple of 4; steps 1
@ and 3 take the registers of the second role.
  ands r0, r4, #3
  add r4, r4, #3
  bic r4, r4, #3
  beq .Lkept_entry0
  cmp r0, #2
  beq .Lkept_entry2
  mov lr, r6
  mov r12, r7
  cmp r0, #1
  beq .Lkept_entry3
  b .Lkept_entry1
.Lkept_entry0:
  cmp r4, #0
  beq .Lkept_done
.Lkept_loop:
  KEPTSTEP r6, r7, r12, lr, r0, a
.Lkept_entry1:
  KEPTSTEP lr, r12, r7, r6, r0, b
.Lkept_entry2:
  KEPTSTEP r6, r7, r12, lr, r0, c
.Lkept_entry3:
  KEPTSTEP lr, r12, r7, r6, r0, d
  subs r4, r4, #4
  bne .Lkept_loop
.Lkept_done:
  ldr r0, [sp]
  stm r0, {r1-r3}
  str r5, [r0, #16]
  str r6, [r0, #20]
  str r7, [r0, #24]
  strd r10, r11, [r0, #36]
  pop {r0, r4-r11, pc}
  .size lgmd_m4_kept_row, .-lgmd_m4_kept_row
  .popsection

  .pushsection .text.lgmd_m4_h_row,"ax",%progbits
  .syntax unified
  .thumb
  .p2align 2
  .global lgmd_m4_h_row
  .hidden lgmd_m4_h_row
  .type lgmd_m4_h_row, %function
  .thumb_func
@ r0 r0 (row of P), r1 v1, r2 v2 (each at pair i), r3 h, r4 pairs left, r5 weights; \a1 \b1 v1 at i - 2 and i,
@ \a2 \b2 v2 at i - 2 and i; r6 r12 lr r11 free. Leaves v1 and v2 at i + 2 in \a1 and \a2, the pointers at i + 2.
@ As h_row: r6 = 2 diag + corner (A), lr = knight, r12 = Y; h = 2^16 Y - 19195 A - 6919 knight in each lane.
  .macro HSTEP a1, b1, a2, b2
  ldr r6, [r1, #-2]
  ldr r12, [r1, #2]
  sadd16 r6, r6, r12
  sadd16 r6, r6, r6
  sadd16 r6, r6, \a2
  ldr \a2, [r2, #4]!
  sadd16 r6, r6, \a2
  ldr lr, [r2, #-6]
  ldr r12, [r2, #-2]
  sadd16 lr, lr, r12
  sadd16 lr, lr, \a1
  ldr \a1, [r1, #4]!
  sadd16 lr, lr, \a1
  ldr r12, [r0, #-2]
  ldr r11, [r0, #2]
  sadd16 r12, r12, r11
  sadd16 r12, r12, \b1
  sadd16 r12, r12, r12
  ldr r11, [r0, #-4]
  sadd16 r12, r12, r11
  ldr r11, [r0, #4]!
  sadd16 r12, r12, r11
  sadd16 r12, r12, \b2
  sadd16 r12, r12, r6
  sadd16 r12, r12, lr
  lsl r11, r12, #16
  smlabb r11, r6, r5, r11
  smlabt r11, lr, r5, r11
  bfc r12, #0, #16
  smlatb r12, r6, r5, r12
  smlatt r12, lr, r5, r12
  strd r11, r12, [r3], #8
  .endm
lgmd_m4_h_row:
  push {r4-r11, lr}
  ldr r4, [r0, #16]
  ldr r5, [r0, #20]
  ldm r0, {r0-r3}
@ Four steps a loop, entered as in lgmd_m4_kept_row (steps 1 and 3 start from the other role's registers).
  ands r6, r4, #3
  add r4, r4, #3
  bic r4, r4, #3
  beq .Lh_entry0
  cmp r6, #2
  beq .Lh_entry0
  ldr r8, [r1, #-4]
  ldr r7, [r1]
  ldr r10, [r2, #-4]
  ldr r9, [r2]
  cmp r6, #1
  beq .Lh_entry3
  b .Lh_entry1
.Lh_entry0:
  cmp r4, #0
  beq .Lh_done
  ldr r7, [r1, #-4]
  ldr r8, [r1]
  ldr r9, [r2, #-4]
  ldr r10, [r2]
  cmp r6, #2
  beq .Lh_entry2
.Lh_loop:
  HSTEP r7, r8, r9, r10
.Lh_entry1:
  HSTEP r8, r7, r10, r9
.Lh_entry2:
  HSTEP r7, r8, r9, r10
.Lh_entry3:
  HSTEP r8, r7, r10, r9
  subs r4, r4, #4
  bne .Lh_loop
.Lh_done:
  pop {r4-r11, pc}
  .size lgmd_m4_h_row, .-lgmd_m4_h_row
  .popsection

  .pushsection .text.lgmd_m4_vsums,"ax",%progbits
  .syntax unified
  .thumb
  .p2align 2
  .global lgmd_m4_vsums
  .hidden lgmd_m4_vsums
  .type lgmd_m4_vsums, %function
  .thumb_func
  .macro VQUAD
  ldrd r6, r7, [r0], #8
  ldrd r8, r9, [r1], #8
  sadd16 r6, r6, r8
  sadd16 r7, r7, r9
  strd r6, r7, [r4], #8
  ldrd r10, r11, [r2], #8
  ldrd r8, r9, [r3], #8
  sadd16 r10, r10, r8
  sadd16 r11, r11, r9
  strd r10, r11, [r5], #8
  .endm
lgmd_m4_vsums:
  push {r4-r11, lr}
  ldr lr, [r0, #24]
  ldm r0, {r0-r5}
@ Two quads a loop; an odd count enters at the second.
  cmp lr, #0
  beq .Lv_done
  tst lr, #1
  beq .Lv_loop
  add lr, lr, #1
  b .Lv_odd
.Lv_loop:
  VQUAD
.Lv_odd:
  VQUAD
  subs lr, lr, #2
  bne .Lv_loop
.Lv_done:
  pop {r4-r11, pc}
  .size lgmd_m4_vsums, .-lgmd_m4_vsums
  .popsection

  .pushsection .text.lgmd_m4_p_quads,"ax",%progbits
  .syntax unified
  .thumb
  .p2align 2
  .global lgmd_m4_p_quads
  .hidden lgmd_m4_p_quads
  .type lgmd_m4_p_quads, %function
  .thumb_func
@ r0 L_{f-1}, r1 L_{f-2} (any alignment), r2 the slot (word aligned), r3 quads left, r12 the sum of |P|.
  .macro PQUAD
  ldr r4, [r0], #4
  ldr r5, [r1], #4
  usada8 r12, r4, r5, r12
  uxtb16 r6, r4
  uxtb16 r7, r5
  ssub16 r6, r6, r7
  uxtb16 r4, r4, ror #8
  uxtb16 r5, r5, ror #8
  ssub16 r4, r4, r5
  pkhbt r7, r6, r4, lsl #16
  pkhtb r8, r4, r6, asr #16
  strd r7, r8, [r2], #8
  .endm
lgmd_m4_p_quads:
  push {r4-r8, lr}
  mov r12, #0
  cmp r3, #0
  beq .Lp_done
  tst r3, #1
  beq .Lp_loop
  add r3, r3, #1
  b .Lp_odd
.Lp_loop:
  PQUAD
.Lp_odd:
  PQUAD
  subs r3, r3, #2
  bne .Lp_loop
.Lp_done:
  mov r0, r12
  pop {r4-r8, pc}
  .size lgmd_m4_p_quads, .-lgmd_m4_p_quads
  .popsection

  .pushsection .text.lgmd_m4_s_row_literal,"ax",%progbits
  .syntax unified
  .thumb
  .p2align 2
  .global lgmd_m4_s_row_literal
  .hidden lgmd_m4_s_row_literal
  .type lgmd_m4_s_row_literal, %function
  .thumb_func
@ r0 in, r1 prev, r2 h, r3 S, r4 cells left, r5 q, r6 mult, r7 half, r8 shift, r9 the OR, r10 stride.
  .macro SCELL load_in, tag
  \load_in
  ldrb r12, [r1], #1
  subs r11, r11, r12
  ldr lr, [r2], #4
  lsl r12, r11, r5
  beq .Ls_st\tag
  teq r11, lr
  bmi .Ls_st\tag
  mla lr, lr, r6, r7
  asr lr, lr, r8
  sub r12, r12, lr
.Ls_st\tag:
  str r12, [r3], #3
  eor lr, r12, r12, asr #31
  orr r9, r9, lr
  .endm
@ Four cells a loop while four are left, then one at a time.
  .macro SCELLS load_in, tag
  subs r4, r4, #4
  blt .Ls_tail\tag
.Ls_four\tag:
  SCELL "\load_in", \tag\()0
  SCELL "\load_in", \tag\()1
  SCELL "\load_in", \tag\()2
  SCELL "\load_in", \tag\()3
  subs r4, r4, #4
  bge .Ls_four\tag
.Ls_tail\tag:
  adds r4, r4, #4
  beq .Ls_done
.Ls_one\tag:
  SCELL "\load_in", \tag\()4
  subs r4, r4, #1
  bne .Ls_one\tag
  b .Ls_done
  .endm
lgmd_m4_s_row_literal:
  push {r4-r11, lr}
  ldr r10, [r0, #36]
  ldm r0, {r0-r8}
  add r3, r3, #1
  mov r9, #0
  cmp r10, #1
  bne .Ls_strided
  SCELLS "ldrb r11, [r0], #1", p
.Ls_strided:
  SCELLS "ldrb r11, [r0]; add r0, r0, r10", g
.Ls_done:
  mov r0, r9
  pop {r4-r11, pc}
  .size lgmd_m4_s_row_literal, .-lgmd_m4_s_row_literal
  .popsection
)");
#endif

namespace lgmd {

namespace {

// w_I of docs/model.md M3 in Q20 (round(w * 2^20)); the kernel's five distinct values.
constexpr std::int32_t kWCorner = 92682;   // 0.25 / sqrt 8, |i| = |j| = 2
constexpr std::int32_t kWKnight = 117234;  // 0.25 / sqrt 5, {|i|, |j|} = {1, 2}
constexpr std::int32_t kWFar = 131072;     // 0.25 / 2, distance 2 on an axis
constexpr std::int32_t kWDiag = 185364;    // 0.25 / sqrt 2, |i| = |j| = 1
constexpr std::int32_t kWNear = 262144;    // 0.25, distance 1 on an axis
constexpr int kIBits = 20;
constexpr int kWIBits = 16;
// Largest |I| in real units: 255 * (sum of the quantised weights) / 2^20.
constexpr double kMaxAbsI = 255.0 * (4.0 * kWCorner + 8.0 * kWKnight + 4.0 * kWFar + 4.0 * kWDiag + 4.0 * kWNear) /
                            static_cast<double>(1 << kIBits);
constexpr int kMaxSBits = 12;
constexpr int kRingRows = 5;

// Decimal places of the Record values (see the header).
constexpr int kKDecimals = 4;
constexpr double kKWholeFrom = 1e11;
constexpr double kKLimit = 999999999999999.0;  // just below 1e15: 15 significant digits
constexpr int kKappaDecimals = 6;
constexpr int kFfiDecimals = 4;

std::size_t cells_of(Size size) {
  return static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
}

constexpr double pow10(int k) {
  double p = 1.0;
  for (int i = 0; i < k; ++i) {
    p *= 10.0;
  }
  return p;
}

// Round half up to an integer, for 0 <= x < 2^62.
std::int64_t round_nonnegative(double x) {
  return static_cast<std::int64_t>(x + 0.5);
}

// The smallest integer >= x, for x >= 0; saturates at INT64_MAX.
std::int64_t ceil_nonnegative(double x) {
  if (!(x < 9.2e18)) {
    return std::numeric_limits<std::int64_t>::max();
  }
  const std::int64_t whole = static_cast<std::int64_t>(x);
  return static_cast<double>(whole) < x ? whole + 1 : whole;
}

// The double nearest to `x` rounded to `decimals` places (one IEEE division: identical everywhere).
double to_decimal(double x, int decimals) {
  const double scale = pow10(decimals);
  return static_cast<double>(round_nonnegative(x * scale)) / scale;
}

// sqrt by Newton's method from a bit-level first guess: only +, * and /, so it is deterministic.
double sqrt_basic(double x) {
  if (!(x > 0.0)) {
    return 0.0;
  }
  double y = std::bit_cast<double>((std::bit_cast<std::uint64_t>(x) >> 1) + 0x1FF8000000000000ULL);
  for (int i = 0; i < 7; ++i) {
    y = 0.5 * (y + x / y);
  }
  return y;
}

// tanh(x) for x >= 0 as (1 - e^-2x) / (1 + e^-2x), with e^-t = 2^-k * e^-r, r in [0, ln 2).
double tanh_basic(double x) {
  if (!(x > 0.0)) {
    return 0.0;
  }
  if (x > 20.0) {
    return 1.0;
  }
  constexpr double kLn2 = 0.69314718055994530942;
  const double t = 2.0 * x;
  const int k = static_cast<int>(t / kLn2);
  const double r = t - static_cast<double>(k) * kLn2;
  double term = 1.0;
  double sum = 1.0;
  for (int i = 1; i <= 18; ++i) {
    term = term * -r / static_cast<double>(i);
    sum += term;
  }
  for (int i = 0; i < k; ++i) {
    sum *= 0.5;
  }
  return (1.0 - sum) / (1.0 + sum);
}

// Row `row` of the ring for rows -2 .. H + 1 (outside rows are zero rows).
int ring_slot(int row) {
  return (row + 2 * kRingRows) % kRingRows;
}

// Halfwords per ring row: 2 zero cells, the row rounded up to 4 cells (P is formed 4 cells at a time), and 4 zero
// cells, so the inhibition of the last (odd) pair of cells reads zeros only. Even, so every row is word aligned.
int ring_pitch(int width) {
  return 2 + (width + 3) / 4 * 4 + 4;
}

std::size_t words_of_bytes(std::size_t bytes) {
  return (bytes + 3) / 4;
}

// The two odd weights of w_I, as the rest are powers of two or multiples of them (docs/firmware.md):
// near = 2^18, far = 2^17, diagonal = 4 D, corner = 2 D, knight = 2 Kn. So I = 2 h with
// h = 2^16 (2 near + far) + D (2 diag + corner) + Kn knight, and with D = 2^16 - 19195, Kn = 2^16 - 6919,
// h = 2^16 Y - (19195 A + 6919 knight) for Y = 2 near + far + A + knight, A = 2 diag + corner:
// Y, A and knight are sums of at most 32 values of |P| <= 255 (|Y| <= 8160), two cells per SADD16, and
// -19195 A - 6919 knight are two signed 16 x 16 multiply-accumulates (SMLAxy) per cell.
constexpr std::int32_t kD = 46341;
constexpr std::int32_t kKn = 58617;
static_assert(kWNear == 4 << 16 && kWFar == 2 << 16 && kWDiag == 4 * kD && kWCorner == 2 * kD && kWKnight == 2 * kKn);
constexpr std::uint32_t kWeightPair = dsp::pack16(kD - (1 << 16), kKn - (1 << 16));  // (-19195, -6919)
// Largest |h| = |I| / 2: 255 * (the sum of the 24 weights) / 2.
constexpr std::int64_t kMaxAbsH = 255LL * (4 * kWCorner + 8 * kWKnight + 4 * kWFar + 4 * kWDiag + 4 * kWNear) / 2;
static_assert(kMaxAbsH < (std::int64_t{1} << 31));

// S is stored in 24 bits (docs/firmware.md), rows of 3W + 1 bytes: cell x in bytes 3x + 1 .. 3x + 3 of its row, so
// the 4-byte word at 3x holds S << 8 over one byte of the cell before (the row's spare first byte for x = 0), and
// one arithmetic shift (free as the shifted operand of an add on the Cortex-M4) reads it. A cell is written as the
// word at 3x + 1, whose top byte is the next cell's first: a row is written from its first cell to its last, and
// its last cell's word ends on the next row's spare byte.
constexpr std::int32_t kMaxS24 = (1 << 23) - 1;
inline std::int32_t load_s24(const std::uint8_t* row, int x) {
  return static_cast<std::int32_t>(dsp::load32(row + 3 * static_cast<std::ptrdiff_t>(x))) >> 8;
}
inline void store_s24(std::uint8_t* row, int x, std::int32_t s) {
  dsp::store32(row + 3 * static_cast<std::ptrdiff_t>(x) + 1, static_cast<std::uint32_t>(s));
}
// Bytes of one row of S, and where L_{f-2} starts in the S buffer: the writes of S row y end at byte
// (y + 1)(3W + 1), before L_{f-2} row y + 3 at H(2W + 1) + 1 + W(y + 3) (the difference is (H - y)(2W + 1) - W > 0
// for y < H), so S overwrites only rows of L_{f-2} already used (the start is rounded up to a word, for the copy
// at the end of a step).
std::ptrdiff_t s_row_bytes(Size size) {
  return 3 * static_cast<std::ptrdiff_t>(size.width) + 1;
}
std::ptrdiff_t luma_prev2_offset(Size size) {
  return (static_cast<std::ptrdiff_t>(size.height) * (2 * static_cast<std::ptrdiff_t>(size.width) + 1) + 1 + 3) / 4 * 4;
}

// W_I * I in Q(q) from h = I / 2 in Q20: round_half_up(h * 2 w_I / 2^(36 - q)) = (h * mult + half) >> shift,
// with the powers of two of 2 w_I taken out of mult (see IntegerDetector::derive). T is int32 where
// kMaxAbsH * mult + half provably fits, else int64.
struct Rounding {
  std::int32_t mult = 0;
  std::int32_t half = 0;
  int shift = 0;
  template <typename T>
  [[nodiscard]] std::int32_t apply(std::int32_t h) const {
    return static_cast<std::int32_t>((static_cast<T>(h) * mult + half) >> shift);
  }
};

// S from E and h (docs/model.md M4): inhibited only where E and I have the same sign.
template <typename T, bool Rectified>
inline std::int32_t s_of(std::int32_t e, std::int32_t h, int q, const Rounding& rd) {
  const std::int32_t e_q = e * (std::int32_t{1} << q);
  if constexpr (!Rectified) {
    // literal (eqs. 6-7): S = E - W_I * I where E and I have the same sign, may change sign. Testing E != 0 and
    // E ^ h >= 0 also takes h = 0 with E > 0, where the rounded W_I * I is 0 anyway.
    const std::int32_t r = rd.apply<T>(h);
    return e_q - ((e ^ h) >= 0 && e != 0 ? r : 0);
  } else {
    if (!((e > 0 && h > 0) || (e < 0 && h < 0))) {
      return e_q;  // E * I <= 0: no inhibition
    }
    // rectified: S = sign(E) * max(0, |E| - W_I * |I|)
    std::int32_t magnitude = (e_q < 0 ? -e_q : e_q) - rd.apply<T>(h < 0 ? -h : h);
    magnitude = magnitude < 0 ? 0 : magnitude;
    return e > 0 ? magnitude : -magnitude;
  }
}

inline std::uint32_t pair_at(const std::int16_t* row, int i) {
  return dsp::load32(row + i);
}

// h = I_f / 2 of one row (docs/firmware.md), two cells at a time: the inhibition sums in halfword lanes (SADD16),
// then per cell two SMLAxy. r0 is P_{f-1} at the row, v1 = P_{f-1}(y-1) + P_{f-1}(y+1), v2 = P_{f-1}(y-2) +
// P_{f-1}(y+2), index 0 = cell -2; h gets the row's cells rounded up to an even count.
void h_row(const std::int16_t* r0, const std::int16_t* v1, const std::int16_t* v2, std::int32_t* h, int w) {
#if LGMD_DSP_NATIVE
  const LgmdHRowState st{r0 + 2, v1 + 2, v2 + 2, h, (w + 1) / 2, kWeightPair};
  lgmd_m4_h_row(&st);
#else
  using dsp::sadd16;
  for (int x = 0; x < w; x += 2) {
    const int i = x + 2;
    const std::uint32_t near = sadd16(sadd16(pair_at(r0, i - 1), pair_at(r0, i + 1)), pair_at(v1, i));
    const std::uint32_t diag = sadd16(pair_at(v1, i - 1), pair_at(v1, i + 1));
    const std::uint32_t far = sadd16(sadd16(pair_at(r0, i - 2), pair_at(r0, i + 2)), pair_at(v2, i));
    const std::uint32_t knight =
        sadd16(sadd16(pair_at(v2, i - 1), pair_at(v2, i + 1)), sadd16(pair_at(v1, i - 2), pair_at(v1, i + 2)));
    const std::uint32_t corner = sadd16(pair_at(v2, i - 2), pair_at(v2, i + 2));
    const std::uint32_t a2 = sadd16(sadd16(diag, diag), corner);
    const std::uint32_t y2 = sadd16(sadd16(sadd16(near, near), far), sadd16(a2, knight));
    // Cell x is lane 0, cell x + 1 lane 1: h = 2^16 Y - 19195 A - 6919 knight, 2^16 Y being the lane moved to
    // (or kept in) the top half.
    h[x] = dsp::smlabt(knight, kWeightPair, dsp::smlabb(a2, kWeightPair, static_cast<std::int32_t>(y2 << 16)));
    h[x + 1] =
        dsp::smlatt(knight, kWeightPair, dsp::smlatb(a2, kWeightPair, static_cast<std::int32_t>(y2 & 0xFFFF0000U)));
  }
#endif
}

// S_f of one row from E = L_f - L_{f-1} and h, stored in 24 bits from the first cell to the last; returns a
// bound B >= max |S| of the row (the OR of |S| or |S| - 1 over the cells, plus one).
template <typename T, bool Rectified>
std::int32_t s_row_cells(const std::int32_t* h, const std::uint8_t* in, std::ptrdiff_t stride, const std::uint8_t* prev,
                         std::uint8_t* s, int w, int q, Rounding rd) {
  std::int32_t bits = 0;
  for (int x = 0; x < w; ++x) {
    const std::int32_t e = static_cast<std::int32_t>(in[static_cast<std::ptrdiff_t>(x) * stride]) - prev[x];
    const std::int32_t v = s_of<T, Rectified>(e, h[x], q, rd);
    store_s24(s, x, v);
    bits |= v ^ (v >> 31);
  }
  return bits + 1;
}

// The 3 x 3 box sums of S along one row (zero padding; `up`/`down` are the zero row at the edges), as running
// column sums: each S is loaded once. run(x0, x1, f) calls f(S(x), 9 Ce(x)) for x0 <= x < x1 <= W - 1, in
// order from x = 0; last(f) does the last cell.
class Ce9Row {
 public:
  Ce9Row(const std::uint8_t* up, const std::uint8_t* mid, const std::uint8_t* down)
      : up_(up), mid_(mid), down_(down), s_centre_(load_s24(mid, 0)), centre_(column(0, s_centre_)) {}
  template <typename F>
  void run(int x0, int x1, F&& f) {
    for (int x = x0; x < x1; ++x) {
      const std::int32_t s_right = load_s24(mid_, x + 1);
      const std::int32_t right = column(x + 1, s_right);
      f(s_centre_, left_ + centre_ + right);
      left_ = centre_;
      centre_ = right;
      s_centre_ = s_right;
    }
  }
  template <typename F>
  void last(F&& f) {
    f(s_centre_, left_ + centre_);
  }

 private:
  [[nodiscard]] std::int32_t column(int x, std::int32_t s_mid) const {
    return load_s24(up_, x) + s_mid + load_s24(down_, x);
  }
  const std::uint8_t* up_;
  const std::uint8_t* mid_;
  const std::uint8_t* down_;
  std::int32_t left_ = 0;
  std::int32_t s_centre_;
  std::int32_t centre_;
};

// Ce9Row for two rows at once, y (`up`) and y + 1 (`down`), from S rows y - 1 (`above`) to y + 2 (`below`): the two
// middle rows' sum is shared by both column sums, so a column costs four loads for two cells. run(x0, x1, f) calls
// f(S(x, y), 9 Ce(x, y), S(x, y + 1), 9 Ce(x, y + 1)).
class Ce9TwoRows {
 public:
  Ce9TwoRows(const std::uint8_t* above, const std::uint8_t* up, const std::uint8_t* down, const std::uint8_t* below)
      : above_(above), up_(up), down_(down), below_(below), s_up_(load_s24(up, 0)), s_down_(load_s24(down, 0)) {
    const std::int32_t mid = s_up_ + s_down_;
    col_up_ = mid + load_s24(above, 0);
    col_down_ = mid + load_s24(below, 0);
    pair_up_ = col_up_;
    pair_down_ = col_down_;
  }
  template <typename F>
  void run(int x0, int x1, F&& f) {
    for (int x = x0; x < x1; ++x) {
      const std::int32_t s_up = load_s24(up_, x + 1);
      const std::int32_t s_down = load_s24(down_, x + 1);
      const std::int32_t mid = s_up + s_down;
      const std::int32_t col_up = mid + load_s24(above_, x + 1);
      const std::int32_t col_down = mid + load_s24(below_, x + 1);
      f(s_up_, pair_up_ + col_up, s_down_, pair_down_ + col_down);
      pair_up_ = col_up_ + col_up;
      pair_down_ = col_down_ + col_down;
      col_up_ = col_up;
      col_down_ = col_down;
      s_up_ = s_up;
      s_down_ = s_down;
    }
  }
  template <typename F>
  void last(F&& f) {
    f(s_up_, pair_up_, s_down_, pair_down_);
  }

 private:
  const std::uint8_t* above_;
  const std::uint8_t* up_;
  const std::uint8_t* down_;
  const std::uint8_t* below_;
  std::int32_t s_up_;
  std::int32_t s_down_;
  std::int32_t col_up_ = 0;
  std::int32_t col_down_ = 0;
  std::int32_t pair_up_ = 0;
  std::int32_t pair_down_ = 0;
};

// max and min of 9 Ce over rows y (`up`) and y + 1 (`down`) into top and bottom.
void ce9_extremes_two_rows(const std::uint8_t* above, const std::uint8_t* up, const std::uint8_t* down,
                           const std::uint8_t* below, int w, std::int32_t& top, std::int32_t& bottom) {
  const auto track = [&](std::int32_t ce9) {
    top = ce9 > top ? ce9 : top;
    bottom = ce9 < bottom ? ce9 : bottom;
  };
#if LGMD_DSP_NATIVE
  const std::int32_t mid = load_s24(up, 0) + load_s24(down, 0);
  LgmdCe9PairState st{above + 3, up + 3, down + 3, below + 3, w - 1, 0, 0, 0, 0, top, bottom};
  st.col_up = mid + load_s24(above, 0);
  st.col_down = mid + load_s24(below, 0);
  st.pair_up = st.col_up;
  st.pair_down = st.col_down;
  lgmd_m4_ce9_extremes_pair(&st);
  top = st.top;
  bottom = st.bottom;
  track(st.pair_up);
  track(st.pair_down);
#else
  Ce9TwoRows walk(above, up, down, below);
  const auto f = [&](std::int32_t, std::int32_t ce9_up, std::int32_t, std::int32_t ce9_down) {
    track(ce9_up);
    track(ce9_down);
  };
  walk.run(0, w - 1, f);
  walk.last(f);
#endif
}

// Adds the kept G of one row to side_sums: x < half, half <= x < right_from (the middle column of an odd width), the
// rest.
void kept_row(const std::uint8_t* above, const std::uint8_t* mid, const std::uint8_t* below, int w, int half,
              int right_from, std::int64_t min_product, std::int64_t (&side_sums)[3]) {
  const auto into = [min_product](std::int64_t& sum) {
    return [&sum, min_product](std::int32_t s, std::int32_t ce9) {
      const std::int64_t g = static_cast<std::int64_t>(s) * ce9;
      sum += g >= min_product ? g : 0;
    };
  };
#if LGMD_DSP_NATIVE
  const std::int32_t s0 = load_s24(mid, 0);
  const std::int32_t col0 = s0 + load_s24(above, 0) + load_s24(below, 0);
  const auto min_bits = static_cast<std::uint64_t>(min_product);
  LgmdKeptRowState st{above + 3,
                      mid + 3,
                      below + 3,
                      0,
                      col0,
                      col0,
                      s0,
                      static_cast<std::uint32_t>(min_bits),
                      static_cast<std::int32_t>(min_bits >> 32),
                      0,
                      0};
  const int ends[3] = {half, right_from, w - 1};
  for (int side = 0, x = 0; side < 3; x = ends[side++]) {
    const auto sum_bits = static_cast<std::uint64_t>(side_sums[side]);
    st.sum_lo = static_cast<std::uint32_t>(sum_bits);
    st.sum_hi = static_cast<std::int32_t>(sum_bits >> 32);
    st.steps = ends[side] - x;
    lgmd_m4_kept_row(&st);
    side_sums[side] =
        static_cast<std::int64_t>((std::uint64_t{static_cast<std::uint32_t>(st.sum_hi)} << 32) | st.sum_lo);
  }
  into(side_sums[2])(st.s, st.pair);
#else
  Ce9Row walk(above, mid, below);
  walk.run(0, half, into(side_sums[0]));
  walk.run(half, right_from, into(side_sums[1]));
  walk.run(right_from, w - 1, into(side_sums[2]));
  walk.last(into(side_sums[2]));
#endif
}

// Copies a frame's luma into a packed buffer.
void copy_luma(const FrameView& frame, std::uint8_t* out) {
  const int w = frame.size.width;
  if (frame.pixel_stride == 1 && frame.row_pitch == w) {
    // One copy: memcpy moves words when both ends are aligned, which rows of an odd width are not.
    std::memcpy(out, frame.data, cells_of(frame.size));
    return;
  }
  for (int y = 0; y < frame.size.height; ++y) {
    const std::uint8_t* in = frame.data + static_cast<std::ptrdiff_t>(y) * frame.row_pitch;
    std::uint8_t* row = out + static_cast<std::ptrdiff_t>(y) * w;
    if (frame.pixel_stride == 1) {
      std::memcpy(row, in, static_cast<std::size_t>(w));
    } else {
      for (int x = 0; x < w; ++x) {
        row[x] = in[static_cast<std::ptrdiff_t>(x) * frame.pixel_stride];
      }
    }
  }
}

}  // namespace

std::size_t IntegerDetector::workspace_words(Size size) {
  const std::size_t n = cells_of(size);
  return words_of_bytes(n) + words_of_bytes(static_cast<std::size_t>(luma_prev2_offset(size)) + n + 3) +
         words_of_bytes(static_cast<std::size_t>(s_row_bytes(size))) +
         (kRingRows + 2) * static_cast<std::size_t>(ring_pitch(size.width)) / 2 +
         (static_cast<std::size_t>(size.width) + 1) / 2 * 2 + static_cast<std::size_t>(size.height);
}

std::uint8_t* IntegerDetector::luma_prev2() const {
  return s_ + luma_prev2_offset(size_);
}

Expected<bool> IntegerDetector::derive(const Params& params) {
  if (Expected<bool> ok = validate(params); !ok) {
    return ok;
  }
  if (params.model != Model::paper) {
    return Error{"model", "the integer path runs only model = paper"};
  }
  if (params.W_I > kIntegerMaxWI) {
    return Error{"W_I", "is above 64, the integer path's maximum"};
  }
  // Largest |S|: |E| <= 255 where no inhibition applies, W_I * |I| where it changes sign (literal).
  const double max_s = params.W_I * kMaxAbsI > 255.0 ? params.W_I * kMaxAbsI : 255.0;
  const double n = static_cast<double>(cells_of(size_));
  int q = kMaxSBits;
  // S must fit the 24 bits it is stored in; the sum over all cells of S * Ce9 must fit int64.
  while (q >= 0) {
    const double s_q = (max_s + 1.0) * static_cast<double>(1 << q);
    if (s_q <= static_cast<double>(kMaxS24) && n * 9.0 * s_q * s_q < 9.2e18) {
      break;
    }
    --q;
  }
  if (q < 0) {
    return Error{"W_I", "is too large for the integer path at this frame size"};
  }
  params_ = params;
  q_s_ = q;
  w_i_q16_ = static_cast<std::int32_t>(round_nonnegative(params.W_I * static_cast<double>(1 << kWIBits)));
  // W_I * I = h * 2 w_I / 2^(36 - q) with 2 w_I = mult * 2^t: the rounding shift is 36 - q - t, or none (and
  // mult * 2^(t - 36 + q) instead) when 2 w_I has that many factors of 2.
  const std::int64_t twice = 2 * std::int64_t{w_i_q16_};
  const int total = kIBits + kWIBits - q;
  const int t = twice == 0 ? 0 : std::countr_zero(static_cast<std::uint64_t>(twice));
  const std::int64_t odd = twice >> t;
  if (t >= total) {
    rounding_mult_ = static_cast<std::int32_t>(odd << (t - total));
    rounding_shift_ = 0;
  } else {
    rounding_mult_ = static_cast<std::int32_t>(odd);
    rounding_shift_ = total - t;
  }
  const std::int64_t half = rounding_shift_ > 0 ? std::int64_t{1} << (rounding_shift_ - 1) : 0;
  wide_ = kMaxAbsH * std::int64_t{rounding_mult_} + half > std::numeric_limits<std::int32_t>::max();
  return true;
}

Expected<IntegerDetector> IntegerDetector::create(Size size, const Params& params, std::span<std::int32_t> workspace) {
  if (Expected<bool> ok = detail::check_frame_size(size); !ok) {
    return ok.error();
  }
  if (workspace.size() < workspace_words(size)) {
    return Error{"workspace", "is smaller than IntegerDetector::workspace_words(size)"};
  }
  IntegerDetector d;
  d.size_ = size;
  if (Expected<bool> ok = d.derive(params); !ok) {
    return ok.error();
  }
  const std::size_t n = cells_of(size);
  d.pitch_ = ring_pitch(size.width);
  std::int32_t* at = workspace.data();
  // unsigned char may alias any object, so the byte buffers live in the int32 workspace.
  d.luma_prev_ = reinterpret_cast<std::uint8_t*>(at);
  at += words_of_bytes(n);
  d.s_ = reinterpret_cast<std::uint8_t*>(at);
  at += words_of_bytes(static_cast<std::size_t>(luma_prev2_offset(size)) + n + 3);
  d.zero_s_ = reinterpret_cast<std::uint8_t*>(at);
  at += words_of_bytes(static_cast<std::size_t>(s_row_bytes(size)));
  // The int16 rows are reached only through memcpy (dsp::load32/store32) and these pointers' arithmetic.
  d.p_ring_ = reinterpret_cast<std::int16_t*>(at);
  d.v1_ = d.p_ring_ + kRingRows * d.pitch_;
  d.v2_ = d.v1_ + d.pitch_;
  at += (kRingRows + 2) * static_cast<std::size_t>(d.pitch_) / 2;
  d.h_ = at;
  at += (static_cast<std::size_t>(size.width) + 1) / 2 * 2;
  d.row_max_s_ = at;
  d.words_ = workspace_words(size);
  d.reset();
  return d;
}

void IntegerDetector::reset() {
  if (luma_prev_ != nullptr) {
    std::memset(luma_prev_, 0, words_ * sizeof(std::int32_t));
  }
  frame_index_ = 0;
  decision_ = DecisionState{};
}

Expected<bool> IntegerDetector::set_params(const Params& params) {
  const IntegerDetector before = *this;
  Expected<bool> ok = derive(params);
  if (!ok) {
    *this = before;
  }
  return ok;
}

// Forms P_{f-1} = L_{f-1} - L_{f-2} of row `row` into its ring slot, four cells at a time (UXTB16, SSUB16), zeros
// outside the frame, and adds its |P| to the FFI sum (USADA8). Cells past the width are masked to zero.
void IntegerDetector::load_p_row(int row) {
  const int w = size_.width;
  std::int16_t* slot = p_ring_ + static_cast<std::ptrdiff_t>(ring_slot(row)) * pitch_ + 2;
  if (row < 0 || row >= size_.height) {
    std::memset(slot, 0, static_cast<std::size_t>((w + 3) / 4 * 4) * sizeof(std::int16_t));
    return;
  }
  const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(row) * w;
  const std::uint8_t* prev = luma_prev_ + base;
  const std::uint8_t* prev2 = luma_prev2() + base;
  std::uint32_t abs_sum = 0;
  const auto quad = [&](int x, std::uint32_t mask) {
    const std::uint32_t a = dsp::load32(prev + x) & mask;
    const std::uint32_t b = dsp::load32(prev2 + x) & mask;
    abs_sum = dsp::usada8(a, b, abs_sum);
    const std::uint32_t even = dsp::ssub16(dsp::uxtb16(a), dsp::uxtb16(b));           // cells x, x + 2
    const std::uint32_t odd = dsp::ssub16(dsp::uxtb16_ror8(a), dsp::uxtb16_ror8(b));  // cells x + 1, x + 3
    dsp::store32(slot + x, dsp::pkhbt16(even, odd));
    dsp::store32(slot + x + 2, dsp::pkhtb16(odd, even));
  };
  int x = 0;
#if LGMD_DSP_NATIVE
  abs_sum = lgmd_m4_p_quads(prev, prev2, slot, w / 4);
  x = w / 4 * 4;
#else
  for (; x + 4 <= w; x += 4) {
    quad(x, 0xFFFFFFFFU);
  }
#endif
  if (x < w) {
    quad(x, (std::uint32_t{1} << (8 * (w - x))) - 1);
  }
  p_prev_abs_sum_ += abs_sum;
}

// I_f row `row` from the ring (w_I is symmetric, so taps of equal weight are summed first, with vertical pairs
// pre-added), then S_f row `row` (docs/model.md M3-M4).
void IntegerDetector::s_row(const FrameView& frame, int row) {
  const int pitch = pitch_;
  std::int16_t* const ring = p_ring_;
  std::int16_t* const v1 = v1_;
  std::int16_t* const v2 = v2_;
  const std::int16_t* rm2 = ring + ring_slot(row - 2) * pitch;
  const std::int16_t* rm1 = ring + ring_slot(row - 1) * pitch;
  const std::int16_t* rp1 = ring + ring_slot(row + 1) * pitch;
  const std::int16_t* rp2 = ring + ring_slot(row + 2) * pitch;
  // The padding cells of every ring row are zero, so those of v1 and v2 stay as reset() left them: zero.
#if LGMD_DSP_NATIVE
  const LgmdVSumsState vs{rm1 + 2, rp1 + 2, rm2 + 2, rp2 + 2, v1 + 2, v2 + 2, (size_.width + 3) / 4};
  lgmd_m4_vsums(&vs);
#else
  const int end = 2 + (size_.width + 3) / 4 * 4;
  for (int i = 2; i < end; i += 2) {
    dsp::store32(v1 + i, dsp::sadd16(pair_at(rm1, i), pair_at(rp1, i)));
    dsp::store32(v2 + i, dsp::sadd16(pair_at(rm2, i), pair_at(rp2, i)));
  }
#endif
  const int w = size_.width;
  h_row(ring + ring_slot(row) * pitch, v1, v2, h_, w);
  const std::ptrdiff_t base = static_cast<std::ptrdiff_t>(row) * w;
  Rounding rd;
  rd.mult = rounding_mult_;
  rd.shift = rounding_shift_;
  rd.half = rounding_shift_ > 0 ? std::int32_t{1} << (rounding_shift_ - 1) : 0;
  const std::uint8_t* in = frame.data + static_cast<std::ptrdiff_t>(row) * frame.row_pitch;
  const std::uint8_t* prev = luma_prev_ + base;
  std::uint8_t* s = s_ + static_cast<std::ptrdiff_t>(row) * s_row_bytes(size_);
  const bool rectified = params_.s_rule == SRule::rectified;
  const std::ptrdiff_t stride = frame.pixel_stride;
  std::int32_t max_abs = 0;
  if (wide_) {
    max_abs = rectified ? s_row_cells<std::int64_t, true>(h_, in, stride, prev, s, w, q_s_, rd)
                        : s_row_cells<std::int64_t, false>(h_, in, stride, prev, s, w, q_s_, rd);
  } else if (rectified) {
    max_abs = s_row_cells<std::int32_t, true>(h_, in, stride, prev, s, w, q_s_, rd);
  } else {
#if LGMD_DSP_NATIVE
    const LgmdSRowState st{in, prev, h_, s, w, q_s_, rd.mult, rd.half, rd.shift, static_cast<std::int32_t>(stride)};
    max_abs = lgmd_m4_s_row_literal(&st) + 1;
#else
    max_abs = s_row_cells<std::int32_t, false>(h_, in, stride, prev, s, w, q_s_, rd);
#endif
  }
  row_max_s_[row] = max_abs;
}

Expected<Record> IntegerDetector::step(const FrameView& frame) {
  if (frame.data == nullptr) {
    return Error{"frame", "has no pixel data"};
  }
  if (frame.size != size_) {
    return Error{"frame", "size differs from the detector's"};
  }
  const int w = size_.width;
  const int h = size_.height;
  const std::size_t n = cells_of(size_);
  if (frame_index_ == 0) {
    // P_0 = 0 and P_{-1} = 0: start with L_{-1} = L_{-2} = L_0.
    copy_luma(frame, luma_prev_);
    copy_luma(frame, luma_prev2());
  }

  // Pass 1: S row by row (the ring runs two rows ahead; S row y overwrites only rows of L_{f-2} already used),
  // and max |Ce| one row behind.
  p_prev_abs_sum_ = 0;
  for (int row = -2; row < 2; ++row) {
    load_p_row(row);
  }
  const auto s_at = [&](int row) -> const std::uint8_t* {
    return row < 0 || row >= h ? zero_s_ : s_ + static_cast<std::ptrdiff_t>(row) * s_row_bytes(size_);
  };
  // max |Ce9| as the largest and the smallest Ce9: two compares per cell that rarely lead to an update.
  std::int32_t top = 0;
  std::int32_t bottom = 0;
  const auto max_row = [&](int y) {
    Ce9Row walk(s_at(y - 1), s_at(y), s_at(y + 1));
    const auto f = [&](std::int32_t, std::int32_t ce9) {
      if (__builtin_expect(ce9 > top, 0)) {
        top = ce9;
      }
      if (__builtin_expect(ce9 < bottom, 0)) {
        bottom = ce9;
      }
    };
    walk.run(0, w - 1, f);
    walk.last(f);
  };
  // Rows y - 1 and y once S row y + 1 is formed.
  const auto max_two_rows = [&](int y) {
    ce9_extremes_two_rows(s_at(y - 2), s_at(y - 1), s_at(y), s_at(y + 1), w, top, bottom);
  };
  for (int y = 0; y < h; ++y) {
    load_p_row(y + 2);
    s_row(frame, y);
    if (y % 2 == 0 && y > 0) {
      max_two_rows(y - 1);
    }
  }
  if (h % 2 == 0) {
    max_two_rows(h - 1);
  } else {
    max_row(h - 1);
  }
  const std::int32_t max_ce9 = top > -bottom ? top : -bottom;

  // omega = 0.01 + max|Ce| / C_w, Ce = Ce9 / (9 * 2^q). G >= T_de  <=>  S_q * Ce9_q >= T_de * omega * 9 * 4^q.
  const double unit = 9.0 * static_cast<double>(std::int64_t{1} << (2 * q_s_));
  const double omega = 0.01 + static_cast<double>(max_ce9) / (9.0 * static_cast<double>(1 << q_s_)) / params_.C_w;
  const double threshold = params_.T_de * omega * unit;
  const std::int64_t min_product = ceil_nonnegative(threshold);

  // Pass 2: K = sum of G over cells with G >= T_de (so |G~| = G, T_de >= 0), split by column for K_left and
  // K_right: x < w / 2, the middle column of an odd width, the rest. G <= |S| * max|Ce9|, so a row whose largest
  // |S| is below ceil(min_product / max|Ce9|) keeps no cell and is skipped.
  std::int64_t side_sums[3] = {0, 0, 0};
  const int half = w / 2;
  const int middle = (w % 2) != 0 ? half : -1;
  std::int32_t s_needed = 0;
  if (min_product > 0) {
    const std::int64_t need = max_ce9 == 0 ? std::numeric_limits<std::int32_t>::max()
                                           : min_product / max_ce9 + (min_product % max_ce9 != 0 ? 1 : 0);
    s_needed = need < std::numeric_limits<std::int32_t>::max() ? static_cast<std::int32_t>(need)
                                                               : std::numeric_limits<std::int32_t>::max();
  }
  const int right_from = middle >= 0 ? half + 1 : half;
  for (int y = 0; y < h; ++y) {
    if (row_max_s_[y] >= s_needed) {
      kept_row(s_at(y - 1), s_at(y), s_at(y + 1), w, half, right_from, min_product, side_sums);
    }
  }
  const std::int64_t product_sum = side_sums[0] + side_sums[1] + side_sums[2];
  // S is no longer needed: L_{f-1} moves to the L_{f-2} place in its buffer, and L_f becomes L_{f-1}.
  std::memcpy(luma_prev2(), luma_prev_, n);
  copy_luma(frame, luma_prev_);

  Record record;
  record.frame = frame_index_;
  double k = static_cast<double>(product_sum) / unit / omega;
  k = k < kKLimit ? k : kKLimit;
  record.K = to_decimal(k, k < kKWholeFrom ? kKDecimals : 0);
  // K_left and K_right as K is made, the middle column's sum halved; each rounded to K's decimals, so
  // K_left + K_right is within 1e-4 of K.
  const auto half_k = [&](std::int64_t side) {
    double v = (static_cast<double>(side) + 0.5 * static_cast<double>(side_sums[1])) / unit / omega;
    v = v < kKLimit ? v : kKLimit;
    return to_decimal(v, v < kKWholeFrom ? kKDecimals : 0);
  };
  record.K_left = half_k(side_sums[0]);
  record.K_right = half_k(side_sums[2]);
  const double ffi_scale = pow10(kFfiDecimals);
  record.ffi = static_cast<double>((p_prev_abs_sum_ * static_cast<std::uint64_t>(ffi_scale) + n / 2) / n) / ffi_scale;
  // [choice] kappa = max(0, tanh((sqrt(K * n_ref / n) - C1) / C2)), as in the float path.
  const double scaled = sqrt_basic(record.K * params_.n_ref / static_cast<double>(n));
  record.kappa = to_decimal(tanh_basic((scaled - params_.C1) / params_.C2), kKappaDecimals);
  decide(record, params_, decision_);
  ++frame_index_;
  return record;
}

namespace {

struct Out {
  char* at;
  char* end;
  bool ok = true;
  void put(char c) {
    if (at == end) {
      ok = false;
      return;
    }
    *at++ = c;
  }
  void put(const char* text) {
    while (*text != '\0') {
      put(*text++);
    }
  }
  void zeros(int count) {
    for (int i = 0; i < count; ++i) {
      put('0');
    }
  }
};

}  // namespace

std::size_t format_decimal(double value, int decimals, char* out, std::size_t capacity) {
  Out o{out, out + capacity};
  const bool negative = value < 0.0;
  const double magnitude = negative ? -value : value;
  std::uint64_t m = static_cast<std::uint64_t>(round_nonnegative(magnitude * pow10(decimals)));
  int d = decimals;
  if (m == 0) {
    o.put('0');
  } else {
    while (m % 10 == 0) {
      m /= 10;
      --d;
    }
    char digits[20];
    int count = 0;
    for (std::uint64_t v = m; v != 0; v /= 10) {
      digits[count++] = static_cast<char>('0' + static_cast<int>(v % 10));
    }
    // digits[count - 1] is the leading digit; value = m * 10^-d, scientific exponent count - 1 - d.
    const int exponent = count - 1 - d;
    const int abs_exp = exponent < 0 ? -exponent : exponent;
    const int len_e = count + (count > 1 ? 1 : 0) + 2 + (abs_exp >= 100 ? 3 : 2);
    const int len_f = d <= 0 ? count - d : (count > d ? count + 1 : 2 + d);
    if (negative) {
      o.put('-');
    }
    if (len_f <= len_e) {  // to_chars prefers fixed on a tie
      if (d <= 0) {
        for (int i = count - 1; i >= 0; --i) o.put(digits[i]);
        o.zeros(-d);
      } else if (count > d) {
        for (int i = count - 1; i >= 0; --i) {
          o.put(digits[i]);
          if (i == d) o.put('.');
        }
      } else {
        o.put("0.");
        o.zeros(d - count);
        for (int i = count - 1; i >= 0; --i) o.put(digits[i]);
      }
    } else {
      o.put(digits[count - 1]);
      if (count > 1) {
        o.put('.');
        for (int i = count - 2; i >= 0; --i) o.put(digits[i]);
      }
      o.put('e');
      o.put(exponent < 0 ? '-' : '+');
      if (abs_exp >= 100) o.put(static_cast<char>('0' + abs_exp / 100));
      o.put(static_cast<char>('0' + abs_exp / 10 % 10));
      o.put(static_cast<char>('0' + abs_exp % 10));
    }
  }
  return o.ok ? static_cast<std::size_t>(o.at - out) : 0;
}

std::size_t format_integer_record_csv(const Record& r, char* out, std::size_t capacity) {
  Out o{out, out + capacity};
  char digits[10];
  int count = 0;
  for (std::uint32_t v = r.frame; count == 0 || v != 0; v /= 10) {
    digits[count++] = static_cast<char>('0' + static_cast<int>(v % 10));
  }
  while (count > 0) {
    o.put(digits[--count]);
  }
  const double values[3] = {r.K, r.kappa, r.ffi};
  const int places[3] = {r.K < kKWholeFrom ? kKDecimals : 0, kKappaDecimals, kFfiDecimals};
  for (int i = 0; i < 3; ++i) {
    o.put(',');
    const std::size_t room = o.ok ? static_cast<std::size_t>(o.end - o.at) : 0;
    const std::size_t len = format_decimal(values[i], places[i], o.at, room);
    if (len == 0) {
      return 0;
    }
    o.at += len;
  }
  for (const bool flag : {r.spike, r.collision, r.ffi_alarm}) {
    o.put(',');
    o.put(flag ? '1' : '0');
  }
  o.put(',');
  for (const char c : command_name(r.command)) {
    o.put(c);
  }
  o.put('\n');
  return o.ok ? static_cast<std::size_t>(o.at - out) : 0;
}

}  // namespace lgmd
