// step() must not touch the heap: count global operator new calls around it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include "test_frames.hpp"

// The replacement pair below is malloc/free on purpose; GCC cannot see that they match.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) {
    return p;
  }
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace lgmd {
namespace {

class NoAllocation : public testing::TestWithParam<Model> {};

TEST_P(NoAllocation, StepAndResetDoNotAllocate) {
  const Size size{99, 72};
  test::OwnedDetector d(size, default_params(GetParam()));
  std::vector<test::Frame> frames;
  std::mt19937 rng(11);
  for (int k = 0; k < 8; ++k) {
    frames.emplace_back(size, static_cast<std::uint8_t>(rng()));
    frames.back().at(k, k) = 255;
  }
  const long before = g_allocations.load();
  for (const auto& f : frames) {
    (void)d.detector.step(f.view());
  }
  d.detector.reset();
  (void)d.detector.step(frames[0].view());
  EXPECT_EQ(g_allocations.load() - before, 0);
  // The counter itself works: a vector allocates.
  const long probe = g_allocations.load();
  std::vector<int> v(10);
  EXPECT_GT(g_allocations.load(), probe);
}

INSTANTIATE_TEST_SUITE_P(EveryModel, NoAllocation,
                         testing::Values(Model::paper, Model::onoff, Model::adaptive, Model::dlgmd, Model::horn,
                                         Model::lplc2),
                         test::model_test_name);

}  // namespace
}  // namespace lgmd
