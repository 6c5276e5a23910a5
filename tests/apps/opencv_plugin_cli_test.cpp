// `lgmd detect` loads OpenCV (the liblgmd_opencv.so plugin) only for inputs that need it, and a plugin that
// cannot be loaded is a one-line error, not a crash.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "lgmd/io/y4m.hpp"

namespace lgmd::test {
namespace {

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

// A 3-frame 16x12 mono Y4M.
void write_clip(const std::string& path) {
  io::Y4mWriter writer(path, {16, 12});
  for (int k = 0; k < 3; ++k) {
    const std::vector<std::uint8_t> pixels(16 * 12, static_cast<std::uint8_t>(40 + 50 * k));
    writer.write(FrameView::gray(pixels.data(), {16, 12}));
  }
  writer.close();
}

// A valid 8x6 8-bit gray PNG (the detector needs at least 5x5).
const std::string kPng(
    "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x08\x00\x00\x00\x06\x08\x00\x00\x00"
    "\x00\xdb\x6e\x80\x27\x00\x00\x00\x2f\x49\x44\x41\x54\x78\xda\x63\x60\x90\xb3\x89\xaa\x98\xb6\xe5\x12\x03\x97\x86"
    "\x5b\x4a\xd3\x82\x7d\x77\x18\x44\x8c\x02\xf2\x7a\x56\x9d\x78\x06\x93\xf9\xc0\x00\x95\xf9\xc5\x00\x95\x61\x01\x00"
    "\x42\xb4\x17\x61\x0d\x1b\xda\x83\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
    104);

// Runs lgmd with the dynamic loader's file log (LD_DEBUG=files) on stderr; skips when the loader ignores it.
CommandResult run_with_loader_log(const std::string& args) {
  CommandResult r = run_shell("LD_DEBUG=files '" + lgmd_binary() + "' " + args);
  if (r.err.find("file=") == std::string::npos) {
    ADD_FAILURE() << "LD_DEBUG=files gave no loader log: " << r.err;
  }
  return r;
}

void expect_no_opencv(const CommandResult& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("liblgmd_opencv"), std::string::npos) << "the OpenCV plugin was loaded";
  EXPECT_EQ(r.err.find("libopencv"), std::string::npos) << "OpenCV was loaded";
  EXPECT_EQ(r.err.find("libavcodec"), std::string::npos) << "FFmpeg was loaded";
}

TEST(OpenCvPluginCli, Y4mPgmAndYuyvRunsDoNotLoadOpenCv) {
  TempDir tmp;
  write_clip(tmp.file("c.y4m"));
  expect_no_opencv(run_with_loader_log("detect " + tmp.file("c.y4m") + " -o /dev/null -q"));
  write_bytes(tmp.file("f.pgm"), "P5\n8 6\n255\n" + std::string(8 * 6, '\x50'));
  expect_no_opencv(run_with_loader_log("detect " + tmp.file("f.pgm") + " -o /dev/null -q"));
  write_bytes(tmp.file("f.raw"), std::string(8 * 6 * 2 * 3, '\x50'));  // three YUYV frames
  expect_no_opencv(run_with_loader_log("detect --yuyv --size 8x6 " + tmp.file("f.raw") + " -o /dev/null -q"));
}

TEST(OpenCvPluginCli, ResizeAndPngLoadThePluginOnDemand) {
  TempDir tmp;
  write_clip(tmp.file("c.y4m"));
  const CommandResult resized = run_with_loader_log("detect " + tmp.file("c.y4m") + " --resize 8x6 -q");
  ASSERT_EQ(resized.status, 0) << resized.err;
  EXPECT_NE(resized.err.find("liblgmd_opencv.so"), std::string::npos);
  EXPECT_NE(resized.err.find("libopencv_imgproc"), std::string::npos);
  EXPECT_EQ(count_lines(resized.out), 4U);  // header and three records

  write_bytes(tmp.file("f.png"), kPng);
  const CommandResult png = run_with_loader_log("detect " + tmp.file("f.png") + " -q");
  ASSERT_EQ(png.status, 0) << png.err;
  EXPECT_NE(png.err.find("libopencv_imgcodecs"), std::string::npos);
  EXPECT_EQ(count_lines(png.out), 2U);
}

void expect_one_line_error(const CommandResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(count_lines(r.err), 1U) << r.err;
  EXPECT_EQ(r.err.rfind("lgmd: error: ", 0), 0U) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(OpenCvPluginCli, MissingPluginIsAOneLineError) {
  TempDir tmp;
  write_bytes(tmp.file("clip.mp4"), "not really a video");
  const std::string missing = "LGMD_OPENCV_PLUGIN=/nonexistent/liblgmd_opencv.so '" + lgmd_binary() + "' detect ";
  const CommandResult video = run_shell(missing + tmp.file("clip.mp4"));
  expect_one_line_error(video, tmp.file("clip.mp4") + ": cannot load the OpenCV video backend " +
                                   "/nonexistent/liblgmd_opencv.so: cannot open shared object file");
  EXPECT_TRUE(video.out.empty()) << video.out;

  write_bytes(tmp.file("f.png"), kPng);
  expect_one_line_error(run_shell(missing + tmp.file("f.png")),
                        tmp.file("f.png") + ": cannot load the OpenCV image decoder /nonexistent/liblgmd_opencv.so");
  write_clip(tmp.file("c.y4m"));
  expect_one_line_error(run_shell(missing + tmp.file("c.y4m") + " --resize 8x6"),
                        tmp.file("c.y4m") + ": cannot load the OpenCV resize backend /nonexistent/liblgmd_opencv.so");
  // Without the plugin, Y4M still works.
  EXPECT_EQ(run_shell(missing + tmp.file("c.y4m") + " -q -o /dev/null").status, 0);
}

TEST(OpenCvPluginCli, AFileThatIsNotThePluginIsAOneLineError) {
  TempDir tmp;
  write_bytes(tmp.file("clip.mp4"), "not really a video");
  write_bytes(tmp.file("fake.so"), "not a shared object");
  const CommandResult r = run_shell("LGMD_OPENCV_PLUGIN='" + tmp.file("fake.so") + "' '" + lgmd_binary() + "' detect " +
                                    tmp.file("clip.mp4"));
  expect_one_line_error(r, "cannot load the OpenCV video backend " + tmp.file("fake.so") + ": ");
}

}  // namespace
}  // namespace lgmd::test
