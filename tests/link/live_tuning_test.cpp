// Live parameter tuning end to end through the real lgmd binary and pseudo-terminals:
// `lgmd detect --serial PTY` answering the requests the test writes on the far end of the line, and
// `lgmd param` against a fake detector the test plays with link::handle, and against the real one.
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lgmd/core/params.hpp"
#include "lgmd/link/decoder.hpp"
#include "lgmd/link/param_service.hpp"
#include "lgmd/link/protocol.hpp"
#include "link_cli_support.hpp"
#include "support/temp_dir.hpp"

namespace lgmd::test {
namespace {

using Clock = std::chrono::steady_clock;

constexpr std::uint8_t kTde = 3;  // ids in param_table()
constexpr std::uint8_t kTs = 4;
constexpr std::uint8_t kNsp = 6;
constexpr std::uint8_t kWI = 0;

// Everything that came back on a line, decoded in order.
struct Wire {
  std::vector<Record> records;
  std::vector<std::pair<std::size_t, link::ParamAck>> acks;  // each with the number of records before it
  std::vector<link::Status> statuses;
  std::vector<link::Frame> requests;
  std::size_t other = 0;
  link::Decoder decoder;

  void feed(std::span<const std::uint8_t> bytes) {
    decoder.feed(bytes, [this](const link::Frame& frame) {
      Record record;
      link::ParamAck ack;
      link::Status status;
      link::ParamSet set;
      link::ParamGet get;
      if (link::parse(frame, record)) {
        records.push_back(record);
      } else if (link::parse(frame, ack)) {
        acks.emplace_back(records.size(), ack);
      } else if (link::parse(frame, status)) {
        statuses.push_back(status);
      } else if (link::parse(frame, set) || link::parse(frame, get)) {
        requests.push_back(frame);
      } else {
        ++other;
      }
    });
  }
};

void write_bytes(int fd, std::span<const std::uint8_t> bytes) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    ASSERT_GT(n, 0);
    bytes = bytes.subspan(static_cast<std::size_t>(n));
  }
}

// A ground station's request frames, numbered by one encoder.
struct Requests {
  link::Encoder encoder;
  std::vector<std::uint8_t> bytes;
  template <typename Message>
  Requests& add(const Message& message) {
    std::uint8_t frame[link::kMaxFrame];
    const std::size_t n = encoder.encode(message, frame);
    bytes.insert(bytes.end(), frame, frame + n);
    return *this;
  }
  Requests& raw(std::initializer_list<std::uint8_t> garbage) {
    bytes.insert(bytes.end(), garbage);
    return *this;
  }
};

// Reads `master` into `wire` until `child` has exited and the line has been quiet for 200 ms, calling
// `after_read` after each chunk. Kills the child after `limit`. Returns its exit status.
int pump(int master, pid_t child, Wire& wire, const std::function<void()>& after_read = {},
         std::chrono::seconds limit = std::chrono::seconds(10)) {
  const Clock::time_point deadline = Clock::now() + limit;
  std::optional<int> status;
  for (;;) {
    pollfd p{master, POLLIN, 0};
    if (::poll(&p, 1, 200) > 0 && (p.revents & POLLIN) != 0) {
      std::uint8_t buf[1024];
      const ssize_t n = ::read(master, buf, sizeof buf);
      if (n > 0) {
        wire.feed({buf, static_cast<std::size_t>(n)});
        if (after_read) {
          after_read();
        }
        if (Clock::now() < deadline) {
          continue;
        }
      }
    }
    if (status) {
      return *status;
    }
    int raw = 0;
    if (::waitpid(child, &raw, WNOHANG) == child) {
      status = exit_code(raw);
    } else if (Clock::now() > deadline) {
      ::kill(child, SIGKILL);
      ADD_FAILURE() << "the child did not finish within the limit";
      status = wait_for(child);
    }
  }
}

// The records `lgmd detect` makes of `clip` with `extra` options, through a file of link frames.
std::vector<Record> reference(const TempDir& dir, const std::string& clip, std::vector<std::string> extra = {}) {
  const std::string frames = dir.file("reference.bin");
  std::vector<std::string> args{"detect", clip, "-q", "--serial", frames, "-o", "/dev/null"};
  args.insert(args.end(), extra.begin(), extra.end());
  EXPECT_EQ(run(args, "", "", ""), 0);
  Wire wire;
  const std::string bytes = slurp(frames);
  wire.feed({reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
  EXPECT_EQ(wire.records.size(), 90U);
  return wire.records;
}

std::size_t spikes(const std::vector<Record>& records, std::size_t from = 0) {
  std::size_t n = 0;
  for (std::size_t i = from; i < records.size(); ++i) {
    n += records[i].spike ? 1 : 0;
  }
  return n;
}

Params with(std::uint8_t id, double value) {
  Params p;
  EXPECT_TRUE(set_param(p, id, value).ok());
  return p;
}

// (a) A set of T_s = 100 sent while detect runs (paced at 40 fps) is acknowledged and applied from
// the next frame: the records before the ack are the reference's, those after have no spike.
TEST(LiveTuning, DetectAppliesASetFromTheNextFrameAndAcksIt) {
  const TempDir dir;
  const std::string clip = make_clip(dir.str(), 40);
  const std::vector<Record> ref = reference(dir, clip);
  ASSERT_EQ(spikes(ref, 45), 5U) << "the clip should spike at frames 61-65";
  PtyPair line;
  ASSERT_FALSE(line.name.empty());
  const pid_t detect =
      spawn({"detect", clip, "--realtime", "--serial", line.name, "-o", "/dev/null"}, "", "", dir.file("detect.err"));
  Wire wire;
  bool sent = false;
  const int status = pump(line.master, detect, wire, [&] {
    if (!sent && wire.records.size() >= 40) {
      sent = true;
      write_bytes(line.master, Requests().add(link::ParamSet{kTs, 100.0}).bytes);
    }
  });
  ASSERT_EQ(status, 0) << slurp(dir.file("detect.err"));
  ASSERT_EQ(wire.records.size(), 90U);
  ASSERT_EQ(wire.acks.size(), 1U);
  EXPECT_EQ(wire.acks[0].second, (link::ParamAck{kTs, link::ParamResult::ok, 100.0}));
  const std::size_t k = wire.acks[0].first;  // records made before the change
  ASSERT_GE(k, 40U);
  ASSERT_LE(k, 60U) << "the set arrived too late to change the spikes at 61-65 (a very slow machine?)";
  for (std::size_t i = 0; i < 90; ++i) {
    const Record& r = wire.records[i];
    if (i < k) {
      EXPECT_EQ(r, ref[i]) << "frame " << i;
    } else {
      EXPECT_FALSE(r.spike) << "frame " << i;
      EXPECT_FALSE(r.collision) << "frame " << i;
      EXPECT_EQ(r.K, ref[i].K) << "frame " << i;  // T_s changes only the spike decision
      EXPECT_EQ(r.kappa, ref[i].kappa) << "frame " << i;
    }
  }
  // The heartbeats tell a ground station which parameters are live.
  ASSERT_GE(wire.statuses.size(), 3U);
  EXPECT_EQ(wire.statuses.front().param_hash, param_hash(Params{}));
  EXPECT_EQ(wire.statuses.back().state, link::DetectorState::stopped);
  EXPECT_EQ(wire.statuses.back().param_hash, param_hash(with(kTs, 100.0)));
  EXPECT_NE(slurp(dir.file("detect.err")).find(": 1 parameter requests answered (0 refused), 0 other frames, "),
            std::string::npos)
      << slurp(dir.file("detect.err"));
}

// (b, c, d) Requests waiting on the line before detect starts: gets answer the current value; invalid
// sets (NaN, out of range, non-integral n_sp), an unknown id and a frame with a bad CRC are refused
// or dropped, garbage is skipped, and the run is exactly the reference run.
TEST(LiveTuning, DetectAnswersGetsRefusesBadSetsAndSkipsGarbage) {
  const TempDir dir;
  const std::string clip = make_clip(dir.str());
  const std::vector<Record> ref = reference(dir, clip);
  PtyPair line;
  ASSERT_FALSE(line.name.empty());
  Requests requests;
  requests.add(link::ParamGet{kTs})
      .raw({0x00, 0x13, 0xA5, 0x5A, 0x07, 0xFF})
      .add(link::ParamSet{kTs, std::numeric_limits<double>::quiet_NaN()})
      .add(link::ParamSet{kTde, -1.0})
      .add(link::ParamSet{kNsp, 2.5})
      .add(link::ParamGet{200});
  std::vector<std::uint8_t> corrupt = Requests().add(link::ParamSet{kTs, 100.0}).bytes;
  corrupt[8] ^= 0x40;  // inside the value: the CRC no longer matches, and T_s = 100 must not be applied
  requests.bytes.insert(requests.bytes.end(), corrupt.begin(), corrupt.end());
  requests.add(link::ParamGet{kTde});
  write_bytes(line.master, requests.bytes);
  const pid_t detect = spawn({"detect", clip, "--serial", line.name, "-o", "/dev/null"}, "", "", dir.file("err"));
  Wire wire;
  ASSERT_EQ(pump(line.master, detect, wire), 0) << slurp(dir.file("err"));
  EXPECT_EQ(wire.records, ref);
  using link::ParamAck;
  using link::ParamResult;
  const std::vector<std::pair<std::size_t, ParamAck>> expected{
      {0, {kTs, ParamResult::ok, 35.0}},         {0, {kTs, ParamResult::rejected, 35.0}},
      {0, {kTde, ParamResult::rejected, 500.0}}, {0, {kNsp, ParamResult::rejected, 5.0}},
      {0, {200, ParamResult::unknown_id, 0.0}},  {0, {kTde, ParamResult::ok, 500.0}},
  };
  EXPECT_EQ(wire.acks, expected);
  EXPECT_EQ(wire.decoder.stats().errors(), 0U);  // what detect sends is clean
  for (const link::Status& s : wire.statuses) {
    EXPECT_EQ(s.param_hash, param_hash(Params{}));
  }
  const std::string err = slurp(dir.file("err"));
  EXPECT_NE(err.find("lgmd detect: 90 frames in "), std::string::npos) << err;
  EXPECT_NE(err.find(": 6 parameter requests answered (4 refused), 0 other frames, "), std::string::npos) << err;
  EXPECT_NE(err.find(" garbage bytes, 1 bad CRC, "), std::string::npos) << err;
  EXPECT_EQ(err.find(" 0 garbage bytes"), std::string::npos) << err;
}

// The integer path is tuned too: a T_de set before frame 0 gives the records of a run started with
// --set T_de=...; a W_I that set_param accepts but the integer path cannot run is refused.
TEST(LiveTuning, IntegerDetectorTakesSetsAndRefusesWhatItCannotRun) {
  const TempDir dir;
  const std::string clip = make_clip(dir.str());
  const std::vector<Record> plain = reference(dir, clip, {"--integer"});
  const std::vector<Record> tuned = reference(dir, clip, {"--integer", "--set", "T_de=2000"});
  ASSERT_NE(plain, tuned) << "T_de = 2000 should change K";
  PtyPair line;
  ASSERT_FALSE(line.name.empty());
  write_bytes(line.master, Requests().add(link::ParamSet{kWI, 100.0}).add(link::ParamSet{kTde, 2000.0}).bytes);
  const pid_t detect =
      spawn({"detect", clip, "-q", "--integer", "--serial", line.name, "-o", "/dev/null"}, "", "", dir.file("err"));
  Wire wire;
  ASSERT_EQ(pump(line.master, detect, wire), 0) << slurp(dir.file("err"));
  EXPECT_EQ(wire.records, tuned);
  ASSERT_EQ(wire.acks.size(), 2U);
  EXPECT_EQ(wire.acks[0].second, (link::ParamAck{kWI, link::ParamResult::rejected, 1.0}));
  EXPECT_EQ(wire.acks[1].second, (link::ParamAck{kTde, link::ParamResult::ok, 2000.0}));
  EXPECT_EQ(wire.statuses.back().param_hash, param_hash(with(kTde, 2000.0)));
}

// A fake detector on the far end of `line`: answers each request with link::handle, after an
// unrelated result, a heartbeat and an ack for another parameter (which `lgmd param` must skip).
// `answer` false: it reads the requests and never answers. Returns the child's exit status.
int fake_detector(PtyPair& line, pid_t child, Params& params, Wire& wire, bool answer = true) {
  std::size_t answered = 0;
  link::Encoder encoder;
  return pump(line.master, child, wire, [&] {
    for (; answer && answered < wire.requests.size(); ++answered) {
      link::ParamAck ack;
      Params scratch = params;
      ASSERT_TRUE(link::handle(scratch, wire.requests[answered], ack));
      params = scratch;
      std::uint8_t frame[link::kMaxFrame];
      std::vector<std::uint8_t> out;
      auto put = [&](std::size_t n) { out.insert(out.end(), frame, frame + n); };
      put(encoder.encode(Record{}, frame));
      put(encoder.encode(link::Status{}, frame));
      put(encoder.encode(link::ParamAck{static_cast<std::uint8_t>(ack.id + 1), link::ParamResult::ok, 7.0}, frame));
      out.push_back(0x42);  // and a little noise
      put(encoder.encode(ack, frame));
      write_bytes(line.master, out);
    }
  });
}

struct ParamRun {
  int status = -1;
  std::string out;
  std::string err;
  Wire wire;  // what lgmd param sent
  double seconds = 0;
};

// (e) lgmd param against a fake detector on the far end of a pty.
class LgmdParam : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_FALSE(line_.name.empty()); }

  // Runs `lgmd param --serial LINE args...` while the fake detector answers (or, `answer` false, not).
  ParamRun param(std::vector<std::string> args, bool answer = true) {
    args.insert(args.begin(), {"param", "--serial", line_.name});
    ParamRun r;
    const Clock::time_point start = Clock::now();
    const pid_t child = spawn(args, "", dir_.file("out"), dir_.file("err"));
    r.status = fake_detector(line_, child, params_, r.wire, answer);
    r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    r.out = slurp(dir_.file("out"));
    r.err = slurp(dir_.file("err"));
    return r;
  }

  const TempDir dir_;
  PtyPair line_;
  Params params_;  // the fake detector's
};

TEST_F(LgmdParam, GetsAndSetsThroughAFakeDetector) {
  ParamRun r = param({"get", "T_s"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "T_s = 35\n");
  ASSERT_EQ(r.wire.requests.size(), 1U);
  link::ParamGet get;
  EXPECT_TRUE(link::parse(r.wire.requests[0], get));
  EXPECT_EQ(get.id, kTs);

  r = param({"--baud", "115200", "set", "T_s", "40.5"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "T_s = 40.5 (accepted)\n");
  EXPECT_EQ(params_.T_s, 40.5);

  r = param({"set", "s_rule", "rectified"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, "s_rule = rectified (accepted)\n");
  EXPECT_EQ(params_.s_rule, SRule::rectified);

  r = param({"get", "T_s"});
  EXPECT_EQ(r.out, "T_s = 40.5\n");
}

TEST_F(LgmdParam, RefusedValuesAreOneLineErrorsWithTheValueStillInUse) {
  ParamRun r = param({"set", "T_s", "nan"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, "lgmd: error: T_s: refused nan, still 35 (must be a finite number; valid: [0, 100])\n");
  EXPECT_EQ(r.wire.requests.size(), 1U);  // sent: the detector decides
  r = param({"set", "n_sp", "0"});
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "lgmd: error: n_sp: refused 0, still 5 (is below its minimum; valid: [1, 1e+06], integers)\n");
  EXPECT_EQ(params_, Params{});
}

TEST_F(LgmdParam, UnknownNamesAndNonNumbersFailBeforeAnythingIsSent) {
  ParamRun r = param({"get", "T_x"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind("lgmd: error: unknown parameter 'T_x' (known: W_I, C_w, ", 0), 0U) << r.err;
  EXPECT_EQ(r.wire.decoder.stats().frames, 0U);
  r = param({"set", "T_s", "abc"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err, "lgmd: error: T_s: 'abc' is not a number\n");
  r = param({"set", "T_s"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("param set: expected NAME VALUE"), std::string::npos) << r.err;
  EXPECT_EQ(r.wire.decoder.stats().frames + r.wire.decoder.stats().garbage_bytes, 0U);
}

TEST_F(LgmdParam, NoAnswerTimesOutAndAMissingDeviceIsNamed) {
  ParamRun r = param({"--timeout", "0.5", "get", "T_s"}, false);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err, "lgmd: error: " + line_.name +
                       ": no answer to get T_s within 0.5 s (is `lgmd detect --serial` running on the other end, "
                       "at the same baud rate?)\n");
  EXPECT_EQ(r.wire.requests.size(), 1U);
  EXPECT_GE(r.seconds, 0.45);
  EXPECT_LT(r.seconds, 3.0);
  const int missing = run({"param", "--serial", "/dev/ttyLGMD-missing", "get", "T_s"}, "", "", dir_.file("e"));
  EXPECT_EQ(missing, 1);
  EXPECT_EQ(slurp(dir_.file("e")), "lgmd: error: /dev/ttyLGMD-missing: no such device or file\n");
  EXPECT_EQ(run({"param", "--serial", dir_.file("e"), "get", "T_s"}, "", "", dir_.file("e2")), 1);
  EXPECT_EQ(slurp(dir_.file("e2")), "lgmd: error: " + dir_.file("e") + ": not a serial port (a tty was expected)\n");
}

// The whole product: lgmd param on one end of a null-modem line (two pseudo-terminals the test
// joins), lgmd detect --realtime on the other. A get, then a set of T_s = 100 that stops the spikes.
TEST(LiveTuning, LgmdParamTunesARunningDetectThroughANullModemLine) {
  const TempDir dir;
  const std::string clip = make_clip(dir.str(), 40);
  const std::vector<Record> ref = reference(dir, clip);
  PtyPair drone;   // detect's end
  PtyPair ground;  // param's end
  ASSERT_FALSE(drone.name.empty());
  ASSERT_FALSE(ground.name.empty());
  const pid_t detect = spawn({"detect", clip, "-q", "--realtime", "--serial", drone.name, "-o", "/dev/null"}, "", "",
                             dir.file("detect.err"));
  Wire downlink;  // what detect sent
  pid_t param = -1;
  int step = 0;  // 0: waiting for frame 10, 1: get running, 2: set running, 3: done
  std::vector<std::string> outputs;
  std::vector<int> statuses;
  const Clock::time_point deadline = Clock::now() + std::chrono::seconds(10);
  std::optional<int> detect_status;
  for (;;) {
    pollfd p[2] = {{drone.master, POLLIN, 0}, {ground.master, POLLIN, 0}};
    if (::poll(p, 2, 100) > 0) {
      std::uint8_t buf[1024];
      if ((p[0].revents & POLLIN) != 0) {
        const ssize_t n = ::read(drone.master, buf, sizeof buf);
        if (n > 0) {
          downlink.feed({buf, static_cast<std::size_t>(n)});
          write_bytes(ground.master, {buf, static_cast<std::size_t>(n)});
        }
      }
      if ((p[1].revents & POLLIN) != 0) {
        const ssize_t n = ::read(ground.master, buf, sizeof buf);
        if (n > 0) {
          write_bytes(drone.master, {buf, static_cast<std::size_t>(n)});
        }
      }
    }
    int raw = 0;
    if (param > 0 && ::waitpid(param, &raw, WNOHANG) == param) {
      statuses.push_back(exit_code(raw));
      outputs.push_back(slurp(dir.file("param.out")) + slurp(dir.file("param.err")));
      param = -1;
    }
    if (param < 0 && step < 2 && (step == 1 || downlink.records.size() >= 10)) {
      const std::vector<std::string> get{"param", "--serial", ground.name, "get", "T_s"};
      const std::vector<std::string> set{"param", "--serial", ground.name, "set", "T_s", "100"};
      param = spawn(step == 0 ? get : set, "", dir.file("param.out"), dir.file("param.err"));
      ++step;
    } else if (param < 0 && step == 2) {
      step = 3;
    }
    if (!detect_status && ::waitpid(detect, &raw, WNOHANG) == detect) {
      detect_status = exit_code(raw);
    }
    if (detect_status && param < 0) {
      break;
    }
    if (Clock::now() > deadline) {
      ::kill(detect, SIGKILL);
      FAIL() << "detect or param hung";
    }
  }
  EXPECT_EQ(detect_status, 0) << slurp(dir.file("detect.err"));
  ASSERT_EQ(statuses, (std::vector<int>{0, 0})) << outputs[0] << outputs[1];
  EXPECT_EQ(outputs, (std::vector<std::string>{"T_s = 35\n", "T_s = 100 (accepted)\n"}));
  ASSERT_EQ(downlink.acks.size(), 2U);
  const std::size_t k = downlink.acks[1].first;
  ASSERT_LE(k, 60U) << "the set came too late to matter (a very slow machine?)";
  ASSERT_EQ(downlink.records.size(), 90U);
  EXPECT_EQ(std::vector<Record>(downlink.records.begin(), downlink.records.begin() + static_cast<std::ptrdiff_t>(k)),
            std::vector<Record>(ref.begin(), ref.begin() + static_cast<std::ptrdiff_t>(k)));
  EXPECT_EQ(spikes(downlink.records, k), 0U);
  EXPECT_GT(spikes(ref, k), 0U);
}

}  // namespace
}  // namespace lgmd::test
