// The vector ray caster, included once per instruction set by camera_simd.cpp inside a `#pragma GCC target`
// region, with LGMD_LANES doubles a vector and LGMD_SQRT(x) the vector square root. Every lane does
// trace_ray's (camera.cpp) IEEE operations in trace_ray's order, without contraction (camera_simd.cpp is
// compiled with -ffp-contract=off), so a lane gives trace_ray's bits; comparisons and selects stand in for
// its branches, with the same ordered comparisons (a NaN compares false in both).

constexpr int kW = LGMD_LANES;
typedef double vd __attribute__((vector_size(kW * 8)));
typedef std::int64_t vl __attribute__((vector_size(kW * 8)));  // a double lane's mask or small integer
typedef std::int32_t vi __attribute__((vector_size(kW * 4)));
typedef std::uint32_t vu __attribute__((vector_size(kW * 4)));

inline vd splat(double x) {
  vd v;
  for (int i = 0; i < kW; ++i) v[i] = x;
  return v;
}
inline vl splat_l(std::int64_t x) {
  vl v;
  for (int i = 0; i < kW; ++i) v[i] = x;
  return v;
}
inline vu splat_u(std::uint32_t x) {
  vu v;
  for (int i = 0; i < kW; ++i) v[i] = x;
  return v;
}
inline vi splat_i(std::int32_t x) {
  vi v;
  for (int i = 0; i < kW; ++i) v[i] = x;
  return v;
}
inline vd load(const double* p) {
  vd v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline bool any(vl m) {
  return LGMD_ANY(m);
}
inline vd fabs_v(vd x) {
  vl bits;
  __builtin_memcpy(&bits, &x, sizeof x);
  bits &= splat_l(0x7FFFFFFFFFFFFFFF);
  __builtin_memcpy(&x, &bits, sizeof x);
  return x;
}
inline vd sel(vl m, vd a, vd b) {
  return m ? a : b;
}
inline vl sel(vl m, vl a, vl b) {
  return m ? a : b;
}
// floor_cell's value for |x| < 2^31 - 1 (the caller checks): truncate, then one down where that rounded up.
inline vi floor32(vd x) {
  const vi i = __builtin_convertvector(x, vi);
  const vl up = __builtin_convertvector(i, vd) > x;
  return i + __builtin_convertvector(up, vi);  // a true mask is -1
}
// hash3 of the cells' low 32 bits (hash3 casts its int64 arguments to uint32: the same bits).
inline vu hash3_v(vi a, vi b, vu seed) {
  vu h = reinterpret_cast<vu&>(a) * 0x9E3779B1u ^ reinterpret_cast<vu&>(b) * 0x85EBCA77u ^ seed;
  h ^= h >> 16;
  h *= 0x7FEB352Du;
  h ^= h >> 15;
  h *= 0x846CA68Bu;
  h ^= h >> 16;
  return h;
}

void trace(const TraceFrame& f, const double* rx, const double* ry, const double* rz, std::size_t n, double* out) {
  constexpr double kInf = __builtin_inf();
  constexpr std::int64_t kPlain = static_cast<std::int64_t>(Texture::Kind::plain);
  constexpr std::int64_t kChecker = static_cast<std::int64_t>(Texture::Kind::checker);
  constexpr std::int64_t kStripes = static_cast<std::int64_t>(Texture::Kind::stripes);
  constexpr std::int64_t kPhoto = static_cast<std::int64_t>(Texture::Kind::photo);
  const std::size_t surfaces = 3 + f.obstacle_count;
  // The room's exit planes relative to the origin, for a direction's sign.
  double exit_pos[3], exit_neg[3];
  for (int a = 0; a < 3; ++a) {
    exit_pos[a] = f.rmax[a] - f.o[a];
    exit_neg[a] = f.rmin[a] - f.o[a];
  }
  const std::size_t blocks = n / kW * kW;
  for (std::size_t i = 0; i < blocks; i += kW) {
    const vd x = load(rx + i), y = load(ry + i), z = load(rz + i);
    const vd d[3] = {f.ex.x * x + f.ey.x * y + f.ez.x * z, f.ex.y * x + f.ey.y * y + f.ez.y * z,
                     f.ex.z * x + f.ey.z * y + f.ez.z * z};
    const vd inv[3] = {1.0 / d[0], 1.0 / d[1], 1.0 / d[2]};
    // The room from inside.
    vd t_best = splat(kInf);
    vl axis = splat_l(0);
    for (int a = 0; a < 3; ++a) {
      const vd t = sel(d[a] > 0.0, splat(exit_pos[a]), splat(exit_neg[a])) * inv[a];
      const vl m = (d[a] != 0.0) & (t < t_best);
      t_best = sel(m, t, t_best);
      axis = sel(m, splat_l(a), axis);
    }
    vl surface = splat_l(0);
    vl pole = splat_l(0);
    for (std::size_t b = 0; b < f.obstacle_count; ++b) {
      const ObstacleGeom& g = f.obstacles[b];
      const vl here = splat_l(static_cast<std::int64_t>(3 + b));
      if (g.pole) {
        const vd qa = d[0] * d[0] + d[1] * d[1];
        const vd qb = 2.0 * (g.fx * d[0] + g.fy * d[1]);
        const vd disc = qb * qb - 4.0 * qa * g.qc;
        const vd t = (-qb - LGMD_SQRT(disc)) / (2.0 * qa);
        const vd zt = f.o[2] + t * d[2];
        const vl side = (qa > 0.0) & (disc >= 0.0) & (t > 0.0) & (t < t_best) & (zt >= g.zmin) & (zt <= g.zmax);
        t_best = sel(side, t, t_best);
        surface = sel(side, here, surface);
        pole = pole | side;
        const vd tt = g.zmax_o * inv[2];
        const vd px = g.fx + tt * d[0], py = g.fy + tt * d[1];
        const vl top = ~side & (d[2] != 0.0) & (tt > 0.0) & (tt < t_best) & (px * px + py * py <= g.r2);
        t_best = sel(top, tt, t_best);
        surface = sel(top, here, surface);
        pole = pole | top;
        continue;
      }
      vd t_near = splat(-kInf), t_far = splat(kInf);
      vl near_axis = splat_l(0);
      for (int a = 0; a < 3; ++a) {
        const vd t0 = g.lo[a] * inv[a];
        const vd t1 = g.hi[a] * inv[a];
        const vl swap = t0 > t1;
        const vd lo = sel(swap, t1, t0), hi = sel(swap, t0, t1);
        const vl m = lo > t_near;
        t_near = sel(m, lo, t_near);
        near_axis = sel(m, splat_l(a), near_axis);
        t_far = sel(hi < t_far, hi, t_far);  // std::min(t_far, hi)
      }
      const vl hit = (t_near <= t_far) & (t_near > 0.0) & (t_near < t_best);
      pole = pole & ~hit;
      t_best = sel(hit, t_near, t_best);
      axis = sel(hit, near_axis, axis);
      surface = sel(hit, here, surface);
    }
    // The room's floor and ceiling.
    surface = sel((surface == 0) & (axis == 2), sel(d[2] < 0.0, splat_l(1), splat_l(2)), surface);
    const vd px = f.o[0] + t_best * d[0], py = f.o[1] + t_best * d[1], pz = f.o[2] + t_best * d[2];
    const vd u = sel(axis == 0, py, px), v = sel(axis == 2, py, pz);
    const vd da = sel(axis == 0, d[0], sel(axis == 1, d[1], d[2]));
    const vl positive = da > 0.0;
    const vl face = 2 * axis + sel(positive, splat_l(0), splat_l(1));
    vd incidence = fabs_v(da);
    incidence = sel(incidence < 0.05, splat(0.05), incidence);  // std::max(|d|, 0.05)
    const vd num = t_best * f.pixel_angle;
    const vd den = static_cast<double>(f.ss) * incidence;
    // The hit surface's texture, lane by lane.
    const SurfaceShade& s0 = f.surfaces[0];
    vl kind = splat_l(s0.kind);
    vd inv_cell = splat(s0.inv_cell), low = splat(s0.low), high = splat(s0.high), mean = splat(s0.mean),
       span = splat(s0.span);
    vu seed = splat_u(s0.seed_mul + s0.face_base);
    for (std::size_t s = 1; s < surfaces; ++s) {
      const vl m = surface == static_cast<std::int64_t>(s);
      if (!any(m)) continue;
      const SurfaceShade& sh = f.surfaces[s];
      kind = sel(m, splat_l(sh.kind), kind);
      inv_cell = sel(m, splat(sh.inv_cell), inv_cell);
      low = sel(m, splat(sh.low), low);
      high = sel(m, splat(sh.high), high);
      mean = sel(m, splat(sh.mean), mean);
      span = sel(m, splat(sh.span), span);
      const vi m32 = __builtin_convertvector(m, vi);
      seed = m32 ? splat_u(sh.seed_mul + sh.face_base) : seed;
    }
    seed += __builtin_convertvector(face, vu);
    const vd cu_x = u * inv_cell, cv_x = v * inv_cell;
    const vl plain = kind == kPlain;
    // Lanes for trace_ray: pole hits, photographs, cells beyond int32.
    const vl in_range = (fabs_v(cu_x) < 2147483647.0) & (fabs_v(cv_x) < 2147483647.0);
    const vl scalar = pole | (kind == kPhoto) | (~plain & ~in_range);
    const vi cu = floor32(cu_x), cv = floor32(cv_x);
    const vl checker_odd = __builtin_convertvector(((cu + cv) & 1) != 0, vl);
    const vl stripe_odd = __builtin_convertvector((cu & 1) != 0, vl);
    const vu h = hash3_v(cu, cv, seed);
    vu h8 = h >> 8;  // < 2^24: as int32 the same value, which converts to double directly
    const vd tile = low + span * __builtin_convertvector(reinterpret_cast<vi&>(h8), vd) * (1.0 / 16777216.0);
    const vd raw =
        sel(kind == kChecker, sel(checker_odd, high, low), sel(kind == kStripes, sel(stripe_odd, high, low), tile));
    // keep = clamp(1.25 - footprint / cell, 0, 1) where the footprint may reach a quarter of a cell (shade).
    const vl fade = ~(num * inv_cell < 0.24 * den);
    vd keep = splat(1.0);
    if (any(fade & ~plain & ~scalar)) {
      vd k = 1.25 - (num / den) * inv_cell;
      k = sel(k < 0.0, splat(0.0), k);  // std::clamp is min(max(k, 0), 1)
      k = sel(1.0 < k, splat(1.0), k);
      keep = sel(fade, k, keep);
    }
    const vd shaded = sel(plain, mean, mean + (raw - mean) * keep);
    const vd face_light = sel(axis == 0, sel(positive, splat(kFaceLight[0]), splat(kFaceLight[1])),
                              sel(axis == 1, sel(positive, splat(kFaceLight[2]), splat(kFaceLight[3])),
                                  sel(positive, splat(kFaceLight[4]), splat(kFaceLight[5]))));
    const vd value = shaded * face_light;
    __builtin_memcpy(out + i, &value, sizeof value);
    if (any(scalar)) {
      for (int l = 0; l < kW; ++l) {
        if (scalar[l] != 0) out[i + l] = trace_ray(f, Vec3{rx[i + l], ry[i + l], rz[i + l]});
      }
    }
  }
  for (std::size_t i = blocks; i < n; ++i) out[i] = trace_ray(f, Vec3{rx[i], ry[i], rz[i]});
}

typedef float vf __attribute__((vector_size(kW * 4)));
typedef std::uint64_t vq __attribute__((vector_size(kW * 8)));

inline vf splat_f(float x) {
  vf v;
  for (int i = 0; i < kW; ++i) v[i] = x;
  return v;
}
inline vf load_f(const float* p) {
  vf v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
inline vf sel(vi m, vf a, vf b) {
  return m ? a : b;
}

// Camera::finish's pixel loop over whole vectors: lane k draws SplitMix64's (k + 1)-th output from the
// frame's state (the sequence's state only steps by a constant: the same words as one after the other).
std::size_t finish(const FinishArgs& a) {
  constexpr std::uint64_t kStep = 0x9e3779b97f4a7c15ULL;
  const std::size_t blocks = a.pixels / kW * kW;
  vq next;
  for (int l = 0; l < kW; ++l) next[l] = static_cast<std::uint64_t>(l) + 1;
  vq total = next - next;
  for (std::size_t i = 0; i < blocks; i += kW) {
    vf v = load_f(a.grey + i);
    if (a.vignette != nullptr) v *= load_f(a.vignette + i);
    vf z = splat_f(0.0f);
    if (a.noisy) {
      vq r = a.state + (i + next) * kStep;
      r = (r ^ (r >> 30)) * 0xbf58476d1ce4e5b9ULL;
      r = (r ^ (r >> 27)) * 0x94d049bb133111ebULL;
      r ^= r >> 31;
      const vq sum = (r & 0xFFFF) + ((r >> 16) & 0xFFFF) + ((r >> 32) & 0xFFFF) + (r >> 48);  // < 2^18
      const vf s = __builtin_convertvector(__builtin_convertvector(sum, vi), vf) - 2.0f * 65535.0f;
      z = a.unit * s;
    }
    if (a.cmos) {
      const vf lit = sel(v < 0.0f, splat_f(0.0f), v);  // std::max(v, 0)
      v = a.gain * (v + LGMD_SQRTF(lit * a.shot_per_grey + a.read2) * z);
    } else {
      if (a.gain != 1.0f) v *= a.gain;
      v += a.sigma * z;
    }
    v = sel(v < 0.0f, splat_f(0.0f), v);  // std::clamp is min(max(v, 0), 255)
    v = sel(255.0f < v, splat_f(255.0f), v);
    const vi q = __builtin_convertvector(v + 0.5f, vi) & 0xFF;  // the int's low byte, as the uint8_t cast
    for (int l = 0; l < kW; ++l) a.out[i + l] = static_cast<std::uint8_t>(q[l]);
    total += __builtin_convertvector(q, vq);
  }
  std::uint64_t sum = 0;
  for (int l = 0; l < kW; ++l) sum += total[l];
  *a.total = sum;
  return blocks;
}

inline vf sample_v(const float* img, int w, int h, vd x, vd y) {
  const double wm = w - 1, hm = h - 1;
  x = sel(x < 0.0, splat(0.0), sel(x > wm, splat(wm), x));
  y = sel(y < 0.0, splat(0.0), sel(y > hm, splat(hm), y));
  vi x0 = __builtin_convertvector(x, vi), y0 = __builtin_convertvector(y, vi);
  x0 = (w - 2 < x0) ? splat_i(w - 2) : x0;  // std::min(x0, w - 2)
  y0 = (h - 2 < y0) ? splat_i(h - 2) : y0;
  const vf fx = __builtin_convertvector(x - __builtin_convertvector(x0, vd), vf);
  const vf fy = __builtin_convertvector(y - __builtin_convertvector(y0, vd), vf);
  const vi at = y0 * w + x0;
  const vf r00 = LGMD_GATHERF(img, at), r01 = LGMD_GATHERF(img + 1, at);
  const vf r10 = LGMD_GATHERF(img + w, at), r11 = LGMD_GATHERF(img + w + 1, at);
  const vf top = r00 + fx * (r01 - r00);
  const vf bottom = r10 + fx * (r11 - r10);
  return top + fy * (bottom - top);
}

// smear_pixel (camera.cpp) for kW pixels of a row at once: its double and float operations lane by lane, the
// taps of each lane in its order (lanes with fewer taps skip the rest).
void smear(const SmearArgs& a) {
  const int blocks = a.w / kW * kW;
  vi lane;
  for (int l = 0; l < kW; ++l) lane[l] = l;
  for (int yi = 0; yi < a.h; ++yi) {
    double lag = 0.0, z = 0.0;
    smear_row(a, yi, lag, z);
    float* out = a.out + static_cast<std::size_t>(yi) * a.w;
    // The terms that do not depend on the column, computed as smear_pixel computes them.
    const double wyz = a.wy * z, dY = -(a.wz - a.wx * z);
    for (int xi = 0; xi < blocks; xi += kW) {
      const vd xd = __builtin_convertvector(xi + lane, vd);
      const vd y = -(xd - a.cx) * a.inv_f;
      const vd dX = -(wyz - a.wz * y), dZ = -(a.wx * y - a.wy);
      const vd rx = -a.focal * (dY - y * dX) * a.fraction_per_s;
      const vd ry = -a.focal * (dZ - z * dX) * a.fraction_per_s;
      const vd blur_px = (fabs_v(rx) + fabs_v(ry)) * a.exposure;
      vi n = splat_i(1);
      if (a.exposure > 0.0) {
        const vi more = 1 + __builtin_convertvector(2.0 * blur_px, vi);
        n = (more < kTaps) ? more : splat_i(kTaps);  // std::min(kTaps, more)
      }
      vf sum = splat_f(0.0f);
      const vd yd = splat(static_cast<double>(yi));
      const vi row = n * kTaps;  // tap_age[n] (lanes with fewer taps read a valid entry, unused)
      for (int j = 0; j < kTaps; ++j) {
        const vi active = j < n;
        if (!any(__builtin_convertvector(active, vl))) break;  // no lane has more taps
        const vd age = lag + LGMD_GATHERD(&a.tap_age[0][0], active ? row + j : splat_i(0));
        const vf s = sample_v(a.image, a.w, a.h, xd + rx * age, yd + ry * age);
        sum = active ? sum + s : sum;
      }
      const vf value = sum / __builtin_convertvector(n, vf);
      __builtin_memcpy(out + xi, &value, sizeof value);
    }
    for (int xi = blocks; xi < a.w; ++xi) out[xi] = smear_pixel(a, xi, yi, lag, z);
  }
}
