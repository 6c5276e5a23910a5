// End-to-end tests of `lgmd detect`, `lgmd params` and the top-level help, through the real binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "lgmd/core/detector.hpp"
#include "lgmd/io/record_format.hpp"
#include "lgmd/io/y4m.hpp"

namespace lgmd::test {
namespace {

// Frame k of a dark square growing on a light background.
std::vector<std::uint8_t> looming_frame(int k, int width) {
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(width * 72));
  const int half = 2 + k * k / 30;
  for (int y = 0; y < 72; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool inside = std::abs(x - width / 2) <= half && std::abs(y - 36) <= half;
      pixels[static_cast<std::size_t>(y * width + x)] = inside ? 30 : 200;
    }
  }
  return pixels;
}

// A mono Y4M of `frames` looming frames, `width` x 72.
void write_looming_clip(const std::string& path, int frames, int width = 99) {
  io::Y4mWriter writer(path, {width, 72});
  for (int k = 0; k < frames; ++k) {
    const std::vector<std::uint8_t> pixels = looming_frame(k, width);
    writer.write(FrameView::gray(pixels.data(), {width, 72}));
  }
  writer.close();
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// One line, naming what it should, and nothing else on stderr.
void expect_one_line_error(const CommandResult& r, const std::string& needle) {
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(count_lines(r.err), 1U) << r.err;
  EXPECT_NE(r.err.find("lgmd: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(DetectCli, CsvHasExactHeaderAndOneRecordPerFrame) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 40);
  const CommandResult r = run_lgmd("detect " + tmp.file("loom.y4m"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.substr(0, r.out.find('\n')), "frame,K,kappa,ffi,spike,collision,ffi_alarm,command");
  EXPECT_EQ(count_lines(r.out), 41U);
  const std::vector<Record> records = io::parse_records(r.out, "stdout");
  ASSERT_EQ(records.size(), 40U);
  EXPECT_EQ(records[0], Record{});  // frame 0 has no predecessor
  EXPECT_NE(r.err.find("40 frames"), std::string::npos) << "summary on stderr: " << r.err;
}

TEST(DetectCli, JsonlAndOutputFileCarryTheSameRecords) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 30);
  const CommandResult csv = run_lgmd("detect -q " + tmp.file("loom.y4m"));
  const CommandResult jsonl =
      run_lgmd("detect --quiet --format jsonl -o " + tmp.file("r.jsonl") + " " + tmp.file("loom.y4m"));
  ASSERT_EQ(jsonl.status, 0) << jsonl.err;
  EXPECT_TRUE(jsonl.out.empty());
  EXPECT_TRUE(csv.err.empty()) << "--quiet prints nothing: " << csv.err;
  const std::string text = read_file(tmp.file("r.jsonl"));
  EXPECT_EQ(text.substr(0, 10), "{\"frame\":0");
  EXPECT_EQ(io::parse_records(text, "jsonl"), io::parse_records(csv.out, "csv"));
}

TEST(DetectCli, StdinPipeEqualsFile) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 20);
  const CommandResult file = run_lgmd("detect -q " + tmp.file("loom.y4m"));
  const CommandResult pipe = run_shell("cat " + tmp.file("loom.y4m") + " | '" + lgmd_binary() + "' detect -q -");
  ASSERT_EQ(pipe.status, 0) << pipe.err;
  EXPECT_EQ(pipe.out, file.out);
}

TEST(DetectCli, ParamsFileAndSetChangeTheResult) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 40);
  const CommandResult printed = run_lgmd("params");
  ASSERT_EQ(printed.status, 0);
  write_bytes(tmp.file("p.toml"), printed.out);
  const CommandResult defaults = run_lgmd("detect -q " + tmp.file("loom.y4m"));
  const CommandResult from_file = run_lgmd("detect -q --params " + tmp.file("p.toml") + " " + tmp.file("loom.y4m"));
  EXPECT_EQ(from_file.out, defaults.out) << "lgmd params prints exactly the defaults";
  const CommandResult eager = run_lgmd("detect -q --set T_s=0 --set n_sp=1 " + tmp.file("loom.y4m"));
  ASSERT_EQ(eager.status, 0) << eager.err;
  EXPECT_NE(eager.out, defaults.out);
  EXPECT_EQ(io::parse_records(eager.out, "x")[1].command, Command::avoid);
  const CommandResult shown = run_lgmd("params --set T_s=12.5 --set s_rule=rectified");
  EXPECT_NE(shown.out.find("T_s = 12.5"), std::string::npos);
  EXPECT_NE(shown.out.find("s_rule = \"rectified\""), std::string::npos);
}

TEST(DetectCli, EveryModelRunsFromTheCommandLineAndFromItsPrintedFile) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 40);
  for (const char* model : {"onoff", "adaptive", "dlgmd", "horn"}) {
    const CommandResult printed = run_lgmd(std::string("params --set model=") + model);
    ASSERT_EQ(printed.status, 0) << printed.err;
    write_bytes(tmp.file("m.toml"), printed.out);
    const CommandResult by_set = run_lgmd(std::string("detect -q --set model=") + model + " " + tmp.file("loom.y4m"));
    const CommandResult by_file = run_lgmd("detect -q --params " + tmp.file("m.toml") + " " + tmp.file("loom.y4m"));
    ASSERT_EQ(by_set.status, 0) << by_set.err;
    EXPECT_EQ(by_file.out, by_set.out) << model;
    const std::vector<Record> records = io::parse_records(by_set.out, model);
    ASSERT_EQ(records.size(), 40U);
    EXPECT_TRUE(std::any_of(records.begin(), records.end(), [](const Record& r) { return r.kappa > 0.0; })) << model;
  }
  // The window rule with every model, and the model's spikes, not the paper's.
  const CommandResult window = run_lgmd(
      "detect -q --set model=horn --set decision=window --set n_window=8 --set n_sp=2 " + tmp.file("loom.y4m"));
  ASSERT_EQ(window.status, 0) << window.err;
}

TEST(DetectCli, BadModelParametersAreOneLineErrors) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 5);
  const std::string clip = " " + tmp.file("loom.y4m");
  expect_one_line_error(run_lgmd("detect --set model=lgmd2" + clip),
                        "model: must be paper, onoff, adaptive, dlgmd, horn or lplc2");
  expect_one_line_error(run_lgmd("detect --set model=onoff --set W_I=2" + clip), "W_I: not a parameter of model onoff");
  expect_one_line_error(run_lgmd("detect --set sfa_tau=3" + clip), "sfa_tau: not a parameter of model paper");
  expect_one_line_error(run_lgmd("detect --set model=horn --set horn_tau=0" + clip),
                        "horn_tau: must be greater than 0");
  expect_one_line_error(run_lgmd("detect --set decision=window --set n_window=3" + clip),
                        "n_sp: must not exceed n_window with decision = window");
  expect_one_line_error(run_lgmd("detect --integer --set model=dlgmd" + clip),
                        "the integer path runs only model = paper");
}

TEST(DetectCli, BadParametersAreOneLineErrors) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 5);
  const std::string clip = " " + tmp.file("loom.y4m");
  expect_one_line_error(run_lgmd("detect --set T_s=-1" + clip), "T_s: must not be negative");
  expect_one_line_error(run_lgmd("detect --set T_s=nan" + clip), "T_s: must be a finite number");
  expect_one_line_error(run_lgmd("detect --set C2=0" + clip), "C2: must be greater than 0");
  expect_one_line_error(run_lgmd("detect --set n_sp=0" + clip), "n_sp");
  expect_one_line_error(run_lgmd("detect --set Ts=3" + clip), "unknown parameter 'Ts'");
  expect_one_line_error(run_lgmd("detect --params /nonexistent.toml" + clip), "/nonexistent.toml");
  write_bytes(tmp.file("bad.toml"), "T_s = 30\nT_de = -4\n");
  expect_one_line_error(run_lgmd("detect --params " + tmp.file("bad.toml") + clip), "bad.toml:2: T_de");
}

TEST(DetectCli, MalformedInputIsAOneLineErrorNamingFileAndFrame) {
  TempDir tmp;
  expect_one_line_error(run_lgmd("detect " + tmp.file("missing.y4m")), "missing.y4m");
  write_bytes(tmp.file("bad.y4m"), "YUV4MPEG2 W0 H72 F30:1 Cmono\n");
  expect_one_line_error(run_lgmd("detect " + tmp.file("bad.y4m")), "bad.y4m");
  write_bytes(tmp.file("huge.y4m"), "YUV4MPEG2 W100000 H100000 F30:1 Cmono\nFRAME\n");
  expect_one_line_error(run_lgmd("detect " + tmp.file("huge.y4m")), "huge.y4m");
  write_bytes(tmp.file("garbage.y4m"), std::string(5000, '\x7f'));
  expect_one_line_error(run_lgmd("detect " + tmp.file("garbage.y4m")), "garbage.y4m");
  write_bytes(tmp.file("tiny.y4m"), "YUV4MPEG2 W4 H4 F30:1 Cmono\nFRAME\n" + std::string(16, 'a'));
  expect_one_line_error(run_lgmd("detect " + tmp.file("tiny.y4m")), "5 x 5");
  expect_one_line_error(run_lgmd("detect --resize 99by72 " + tmp.file("tiny.y4m")), "99by72");
  expect_one_line_error(run_lgmd("detect --yuyv " + tmp.file("tiny.y4m")), "--size");
}

TEST(DetectCli, TruncatedClipKeepsTheRecordsBeforeTheBadFrame) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 12);
  std::string bytes = read_file(tmp.file("loom.y4m"));
  bytes.resize(bytes.size() - 1000);  // the last frame loses 1000 of its 7128 bytes
  write_bytes(tmp.file("cut.y4m"), bytes);
  const CommandResult r = run_lgmd("detect -q -o " + tmp.file("r.csv") + " " + tmp.file("cut.y4m"));
  expect_one_line_error(r, "frame 11");
  EXPECT_NE(r.err.find("cut.y4m"), std::string::npos);
  EXPECT_EQ(io::read_records(tmp.file("r.csv")).size(), 11U);
}

TEST(DetectCli, RawYuyvIsReadThroughItsLumaBytes) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 15, 98);
  std::string yuyv;  // the same frames as YUYV: Y in even bytes, chroma in odd bytes
  for (int k = 0; k < 15; ++k) {
    const std::vector<std::uint8_t> y = looming_frame(k, 98);
    for (std::size_t i = 0; i < y.size(); ++i) {
      yuyv += static_cast<char>(y[i]);
      yuyv += static_cast<char>(i % 2 == 0 ? 90 : 160);
    }
  }
  write_bytes(tmp.file("cam.yuyv"), yuyv);
  const CommandResult reference = run_lgmd("detect -q " + tmp.file("loom.y4m"));
  const CommandResult raw = run_lgmd("detect -q --yuyv --size 98x72 " + tmp.file("cam.yuyv"));
  ASSERT_EQ(raw.status, 0) << raw.err;
  EXPECT_EQ(raw.out, reference.out);
  expect_one_line_error(run_lgmd("detect --yuyv --size 99x72 " + tmp.file("cam.yuyv")), "even");
  write_bytes(tmp.file("cut.yuyv"), yuyv.substr(0, yuyv.size() - 10));
  expect_one_line_error(run_lgmd("detect -q --yuyv --size 98x72 " + tmp.file("cut.yuyv")), "frame 14");
}

TEST(DetectCli, IntegerPathStaysWithinTheModelsTolerance) {
  TempDir tmp;
  write_looming_clip(tmp.file("loom.y4m"), 45);
  // Table 1 is too conservative for this small clip; these make it collide from frame 26.
  const std::string args = "detect -q --set T_de=100 --set C1=100 " + tmp.file("loom.y4m");
  const std::vector<Record> reference = io::parse_records(run_lgmd(args).out, "f");
  const CommandResult integer = run_lgmd(args + " --integer");
  ASSERT_EQ(integer.status, 0) << integer.err;
  const std::vector<Record> fixed = io::parse_records(integer.out, "i");
  ASSERT_EQ(fixed.size(), reference.size());
  bool any_collision = false;
  for (std::size_t k = 0; k < fixed.size(); ++k) {
    EXPECT_NEAR(fixed[k].kappa, reference[k].kappa, 0.03) << k;  // docs/model.md, integer path
    EXPECT_EQ(fixed[k].collision, reference[k].collision) << k;
    any_collision = any_collision || fixed[k].collision;
  }
  EXPECT_TRUE(any_collision) << "the looming clip should collide, or this test compares nothing";
}

TEST(DetectCli, HelpAndVersion) {
  const CommandResult help = run_lgmd("--help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.out.find("detect"), std::string::npos);
  EXPECT_NE(help.out.find("params"), std::string::npos);
  const CommandResult detect_help = run_lgmd("detect --help");
  EXPECT_EQ(detect_help.status, 0);
  EXPECT_NE(detect_help.out.find("Examples:"), std::string::npos);
  EXPECT_NE(detect_help.out.find("--resize"), std::string::npos);
  const CommandResult version = run_lgmd("--version");
  EXPECT_EQ(version.status, 0);
  EXPECT_EQ(version.out.substr(0, 5), "lgmd ");
  EXPECT_NE(version.out.find(std::string("(fast path: ") + Detector::instruction_set() + ")"), std::string::npos)
      << version.out;
  EXPECT_NE(run_lgmd("").status, 0);
  EXPECT_NE(run_lgmd("frobnicate").status, 0);
}

}  // namespace
}  // namespace lgmd::test
