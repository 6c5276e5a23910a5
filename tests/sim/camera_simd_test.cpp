// The vector ray casters (AVX2, AVX-512) against the scalar one: random rays in random scenes must give each
// ray's double light bit for bit, and random cameras and poses every pixel's float (the seeded flights depend
// on it).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "camera_trace.hpp"
#include "lgmd/sim/camera.hpp"

namespace lgmd::sim {
namespace {

Texture random_texture(random::Rng& rng, const std::shared_ptr<const PhotoSet>& photos) {
  Texture t;
  t.kind = static_cast<Texture::Kind>(rng.uniform_int(0, photos ? 4 : 3));
  if (t.kind == Texture::Kind::photo) t.photos = photos;
  t.cell = rng.uniform(0.05, 1.0);
  t.low = rng.uniform(0.0, 120.0);
  t.high = rng.uniform(t.low, 255.0);
  t.seed = static_cast<std::uint32_t>(rng.next());
  return t;
}

Scene random_scene(random::Rng& rng, const std::shared_ptr<const PhotoSet>& photos) {
  Scene s;
  s.room.min = Vec3{0.0, 0.0, 0.0};
  s.room.max = Vec3{rng.uniform(4.0, 20.0), rng.uniform(3.0, 10.0), rng.uniform(2.0, 4.0)};
  s.room.texture = random_texture(rng, photos);
  s.floor = random_texture(rng, photos);
  s.ceiling = random_texture(rng, photos);
  s.light = rng.uniform(0.3, 1.2);
  const int boxes = static_cast<int>(rng.uniform_int(0, 4));
  for (int b = 0; b < boxes; ++b) {
    Box box;
    const double w = rng.uniform(0.1, 1.2), dy = rng.uniform(0.1, 1.2);
    const double cx = rng.uniform(0.5, s.room.max.x - 0.5), cy = rng.uniform(0.5, s.room.max.y - 0.5);
    box.min = Vec3{cx - 0.5 * w, cy - 0.5 * dy, 0.0};
    box.max = Vec3{cx + 0.5 * w, cy + 0.5 * dy, rng.uniform(0.3, s.room.max.z)};
    box.shape = rng.uniform() < 0.4 ? Box::Shape::pole : Box::Shape::box;
    box.texture = random_texture(rng, photos);
    s.obstacles.push_back(box);
  }
  return s;
}

Pose random_pose(random::Rng& rng, const Scene& s, bool level) {
  Pose p;
  p.position = Vec3{rng.uniform(0.2, s.room.max.x - 0.2), rng.uniform(0.2, s.room.max.y - 0.2),
                    rng.uniform(0.1, s.room.max.z - 0.1)};
  // Level poses give rays with exact zero components (the centre column and row), the slab tests' edge case.
  if (!level) {
    p.attitude = from_euler(Euler{rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(-kPi, kPi)});
  }
  return p;
}

// One ray's double light, before the pixel sum rounds it to float (which would hide an ulp): the vector paths
// against trace_ray, ray by ray.
TEST(CameraSimd, RandomRaysGiveTheScalarRaysBits) {
  std::vector<std::uint8_t> gray(16 * 16);
  for (std::size_t i = 0; i < gray.size(); ++i) gray[i] = static_cast<std::uint8_t>(i * 7 % 256);
  const auto photos = std::make_shared<const PhotoSet>(PhotoSet{Photo::from_gray("t", gray.data(), 16, 16)});
  random::Rng rng(99);
  constexpr std::size_t kRays = 2003;  // not a multiple of a vector
  std::vector<double> rx(kRays), ry(kRays), rz(kRays), vec(kRays);
  int paths = 0;
  std::size_t differing_from_shade = 0;
  for (const int path : {1, 2}) {
    if (!detail::simd_available(path)) continue;
    ++paths;
    for (int trial = 0; trial < 200; ++trial) {
      const Scene scene = random_scene(rng, photos);
      const Pose pose = random_pose(rng, scene, trial % 4 == 0);
      const Vec3 ex = rotate(pose.attitude, Vec3{1.0, 0.0, 0.0}), ey = rotate(pose.attitude, Vec3{0.0, 1.0, 0.0}),
                 ez = rotate(pose.attitude, Vec3{0.0, 0.0, 1.0});
      detail::TraceScratch scratch;
      const detail::TraceFrame f = detail::make_frame(scene, pose.position, ex, ey, ez, rng.uniform(0.002, 0.05),
                                                      static_cast<int>(rng.uniform_int(1, 3)), scratch);
      for (std::size_t i = 0; i < kRays; ++i) {
        Vec3 r{rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)};
        // Some rays along the body axes' planes and axes: exact zero components.
        if (i % 7 == 0) r.y = 0.0;
        if (i % 11 == 0) r.z = 0.0;
        if (i % 13 == 0) r.x = 0.0;
        if (norm(r) < 1e-3) r = Vec3{1.0, 0.0, 0.0};
        r = (1.0 / norm(r)) * r;
        rx[i] = r.x;
        ry[i] = r.y;
        rz[i] = r.z;
      }
      ASSERT_TRUE(detail::trace_rays_simd(f, rx.data(), ry.data(), rz.data(), kRays, vec.data(), path));
      for (std::size_t i = 0; i < kRays; ++i) {
        const double ref = detail::trace_ray(f, Vec3{rx[i], ry[i], rz[i]});
        std::uint64_t a = 0, b = 0;
        std::memcpy(&a, &ref, 8);
        std::memcpy(&b, &vec[i], 8);
        ASSERT_EQ(a, b) << "path " << path << " trial " << trial << " ray " << i << ": " << ref << " vs " << vec[i];
        // Rays whose light is not a texture's plain low, high or mean: where the texture's fading shows.
        differing_from_shade += std::floor(ref) != ref ? 1 : 0;
      }
    }
  }
  if (paths == 0) GTEST_SKIP() << "no vector path on this CPU";
  EXPECT_GT(differing_from_shade, 1000u);  // the comparison saw non-trivial values
}

TEST(CameraSimd, EveryVectorPathGivesTheScalarBits) {
  std::vector<std::uint8_t> gray(32 * 24);
  for (std::size_t i = 0; i < gray.size(); ++i) gray[i] = static_cast<std::uint8_t>((i * 37 + i / 32 * 11) % 256);
  const auto photos = std::make_shared<const PhotoSet>(PhotoSet{Photo::from_gray("t", gray.data(), 32, 24)});
  random::Rng rng(2024);
  int compared = 0;
  for (const Camera::RayPath path : {Camera::RayPath::best, Camera::RayPath::avx2, Camera::RayPath::avx512}) {
    if (!Camera::ray_path_available(path)) {
      std::printf("ray path %d not on this CPU: not compared\n", static_cast<int>(path));
      continue;
    }
    for (int trial = 0; trial < 60; ++trial) {
      CameraConfig c;
      c.width = static_cast<int>(rng.uniform_int(5, 61));  // widths that leave a partial vector
      c.height = static_cast<int>(rng.uniform_int(5, 40));
      c.hfov_deg = rng.uniform(30.0, 120.0);
      c.tilt_deg = rng.uniform(-20.0, 30.0);
      c.supersample = static_cast<int>(rng.uniform_int(1, 3));
      const Scene scene = random_scene(rng, photos);
      Camera scalar(c), vector(c);
      scalar.set_ray_path(Camera::RayPath::scalar);
      vector.set_ray_path(path);
      const std::size_t pixels = static_cast<std::size_t>(c.width) * c.height;
      for (int p = 0; p < 4; ++p) {
        const Pose pose = random_pose(rng, scene, p == 0);
        std::vector<float> a(pixels, 1.5f), b(pixels, 1.5f);
        scalar.accumulate(scene, pose, a.data());
        vector.accumulate(scene, pose, b.data());
        for (std::size_t k = 0; k < pixels; ++k) {
          std::uint32_t ua = 0, ub = 0;
          std::memcpy(&ua, &a[k], 4);
          std::memcpy(&ub, &b[k], 4);
          ASSERT_EQ(ua, ub) << "path " << static_cast<int>(path) << " trial " << trial << " pose " << p << " pixel "
                            << k << ": " << a[k] << " vs " << b[k];
        }
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 60 * 4 *
                          (1 + (Camera::ray_path_available(Camera::RayPath::avx2) ? 1 : 0) +
                           (Camera::ray_path_available(Camera::RayPath::avx512) ? 1 : 0)));
}

// The arena's own camera and scene, close to the box: the flights' case, through render's rounding too.
TEST(CameraSimd, TheArenaFrameIsTheSameImage) {
  Scene s;
  s.room.min = Vec3{0.0, 0.0, 0.0};
  s.room.max = Vec3{10.0, 6.0, 3.0};
  s.room.texture = Texture{Texture::Kind::tiles, 0.25, 80.0, 180.0, 1};
  s.floor = Texture{Texture::Kind::tiles, 0.20, 60.0, 160.0, 1};
  s.ceiling = Texture{Texture::Kind::plain, 1.0, 200.0, 200.0, 1};
  Box box;
  box.min = Vec3{4.7, 2.7, 0.0};
  box.max = Vec3{5.3, 3.3, 2.0};
  box.texture = Texture{Texture::Kind::checker, 0.15, 20.0, 120.0, 1};
  s.obstacles.push_back(box);
  Camera scalar, vector;
  scalar.set_ray_path(Camera::RayPath::scalar);
  random::Rng ra(5), rb(5);
  std::vector<std::uint8_t> a, b;
  for (int i = 0; i < 20; ++i) {
    const Pose pose{Vec3{1.0 + 0.19 * i, 3.0 + 0.01 * i, 1.0}, from_euler(Euler{0.02, 0.05, 0.01 * i})};
    scalar.render(s, &pose, 1, ra, a);
    vector.render(s, &pose, 1, rb, b);
    ASSERT_EQ(a, b) << "frame " << i;
  }
}

// The smear's floats before rounding (which would hide an ulp): random images and rotations, the vector
// paths against smear_pixel.
TEST(CameraSimd, TheSmearGivesTheScalarFloats) {
  random::Rng rng(31);
  int paths = 0;
  for (const int path : {1, 2}) {
    if (!detail::simd_available(path)) continue;
    ++paths;
    for (int trial = 0; trial < 100; ++trial) {
      detail::SmearArgs a;
      a.w = static_cast<int>(rng.uniform_int(5, 70));
      a.h = static_cast<int>(rng.uniform_int(5, 50));
      std::vector<float> image(static_cast<std::size_t>(a.w) * a.h), out(image.size(), -1.0f);
      for (float& v : image) v = static_cast<float>(rng.uniform(0.0, 255.0));
      a.image = image.data();
      a.out = out.data();
      a.cx = 0.5 * a.w - 0.5;
      a.cy = 0.5 * a.h - 0.5;
      a.focal = rng.uniform(20.0, 90.0);
      a.inv_f = 1.0 / a.focal;
      a.exposure = trial % 5 == 0 ? 0.0 : rng.uniform(0.001, 0.03);
      a.readout = trial % 3 == 0 ? 0.0 : rng.uniform(0.0, 0.03);
      a.fraction_per_s = 1.0 / std::max(a.exposure + a.readout, 1e-3);
      a.wx = rng.uniform(-0.05, 0.05);
      a.wy = rng.uniform(-0.05, 0.05);
      a.wz = rng.uniform(-0.05, 0.05);
      for (int n = 1; n <= detail::kTaps; ++n) {
        for (int j = 0; j < n; ++j) a.tap_age[n][j] = a.exposure * (j + 0.5) / n;
      }
      ASSERT_TRUE(detail::smear_simd(a, path));
      for (int yi = 0; yi < a.h; ++yi) {
        double lag = 0.0, z = 0.0;
        detail::smear_row(a, yi, lag, z);
        for (int xi = 0; xi < a.w; ++xi) {
          const float ref = detail::smear_pixel(a, xi, yi, lag, z);
          const float got = out[static_cast<std::size_t>(yi) * a.w + xi];
          std::uint32_t ua = 0, ub = 0;
          std::memcpy(&ua, &ref, 4);
          std::memcpy(&ub, &got, 4);
          ASSERT_EQ(ua, ub) << "path " << path << " trial " << trial << " pixel " << xi << "," << yi;
        }
      }
    }
  }
  if (paths == 0) GTEST_SKIP() << "no vector path on this CPU";
}

// Every camera effect (smear, rolling shutter, vignetting, CMOS noise, auto exposure) and the plain Gaussian
// noise, scalar against vector: the same bytes and the same exposure gain, frame after frame.
TEST(CameraSimd, EveryCameraEffectGivesTheSameImage) {
  random::Rng scene_rng(11);
  const Scene s = random_scene(scene_rng, nullptr);
  for (const Camera::RayPath path : {Camera::RayPath::best, Camera::RayPath::avx2, Camera::RayPath::avx512}) {
    for (int variant = 0; variant < 3; ++variant) {
      CameraConfig c;
      c.width = 53;  // a partial vector at the end
      c.height = 31;
      if (variant == 0) {
        c.readout_s = 0.02;
        c.vignetting = 0.3;
        c.noise_model = CameraConfig::Noise::cmos;
        c.auto_exposure = true;
      }
      if (variant == 2) c.noise_sigma = 0.0;
      Camera scalar(c), vector(c);
      scalar.set_ray_path(Camera::RayPath::scalar);
      vector.set_ray_path(path);
      random::Rng ra(variant + 1), rb(variant + 1);
      std::vector<std::uint8_t> a, b;
      for (int i = 0; i < 12; ++i) {
        const Pose end{Vec3{1.0 + 0.2 * i, 1.5, 1.0}, from_euler(Euler{0.02, 0.05, 0.3 * i})};
        const Pose start{end.position, from_euler(Euler{0.02, 0.05, 0.3 * i - 0.01 * i})};
        scalar.render_smeared(s, start, end, ra, a);
        vector.render_smeared(s, start, end, rb, b);
        ASSERT_EQ(a, b) << "path " << static_cast<int>(path) << " variant " << variant << " frame " << i;
        ASSERT_EQ(scalar.gain(), vector.gain());
      }
      EXPECT_EQ(ra.next(), rb.next());  // the same draws from the generator
    }
  }
}

}  // namespace
}  // namespace lgmd::sim
