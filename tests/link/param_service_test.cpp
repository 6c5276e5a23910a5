#include "lgmd/link/param_service.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>

namespace lgmd::link {
namespace {

constexpr std::uint8_t kTs = 4;  // T_s in param_table()

TEST(ParamService, TableIdFourIsTs) {
  EXPECT_STREQ(param_table()[kTs].name, "T_s");
}

TEST(ParamService, SetsAValidValue) {
  Params p;
  const ParamAck ack = handle(p, ParamSet{kTs, 50.0});
  EXPECT_EQ(ack, (ParamAck{kTs, ParamResult::ok, 50.0}));
  EXPECT_EQ(p.T_s, 50.0);
}

TEST(ParamService, RejectsOutOfRangeAndNonFiniteLeavingTheValue) {
  Params p;
  EXPECT_EQ(handle(p, ParamSet{kTs, 101.0}), (ParamAck{kTs, ParamResult::rejected, 35.0}));
  EXPECT_EQ(handle(p, ParamSet{kTs, std::numeric_limits<double>::quiet_NaN()}),
            (ParamAck{kTs, ParamResult::rejected, 35.0}));
  EXPECT_EQ(handle(p, ParamSet{6, 2.5}), (ParamAck{6, ParamResult::rejected, 5.0}));  // n_sp must be an integer
  EXPECT_EQ(p, Params{});
}

TEST(ParamService, UnknownIdAndGet) {
  Params p;
  const auto n = static_cast<std::uint8_t>(param_table().size());
  EXPECT_EQ(handle(p, ParamSet{n, 1.0}), (ParamAck{n, ParamResult::unknown_id, 0.0}));
  EXPECT_EQ(handle(p, ParamGet{n}), (ParamAck{n, ParamResult::unknown_id, 0.0}));
  EXPECT_EQ(handle(p, ParamGet{9}), (ParamAck{9, ParamResult::ok, 0.0}));  // s_rule literal
  p.s_rule = SRule::rectified;
  EXPECT_EQ(handle(p, ParamGet{9}), (ParamAck{9, ParamResult::ok, 1.0}));
}

// The frame-level handler answers exactly the request frames, as the typed handlers do.
TEST(ParamService, HandlesRequestFramesAndNothingElse) {
  auto frame_of = [](const auto& message) {
    Encoder encoder;
    std::uint8_t bytes[kMaxFrame];
    const std::size_t n = encoder.encode(message, bytes);
    Frame frame;
    frame.id = bytes[3];
    frame.length = bytes[5];
    std::copy(bytes + kHeaderSize, bytes + n - kCrcSize, frame.payload);
    return frame;
  };
  Params p;
  ParamAck ack;
  EXPECT_TRUE(handle(p, frame_of(ParamSet{kTs, 50.0}), ack));
  EXPECT_EQ(ack, (ParamAck{kTs, ParamResult::ok, 50.0}));
  EXPECT_EQ(p.T_s, 50.0);
  EXPECT_TRUE(handle(p, frame_of(ParamSet{kTs, -1.0}), ack));
  EXPECT_EQ(ack, (ParamAck{kTs, ParamResult::rejected, 50.0}));
  EXPECT_TRUE(handle(p, frame_of(ParamGet{3}), ack));
  EXPECT_EQ(ack, (ParamAck{3, ParamResult::ok, 500.0}));
  const ParamAck before = ack;
  EXPECT_FALSE(handle(p, frame_of(ParamAck{kTs, ParamResult::ok, 1.0}), ack));
  EXPECT_FALSE(handle(p, frame_of(Record{}), ack));
  EXPECT_FALSE(handle(p, frame_of(Status{}), ack));
  EXPECT_EQ(ack, before);
  EXPECT_EQ(p.T_s, 50.0);
}

}  // namespace
}  // namespace lgmd::link
