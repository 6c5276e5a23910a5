// The flight controller's tick must not touch the heap (it runs on a flight controller).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "lgmd/control/flight_controller.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace lgmd::control {
namespace {

TEST(FlightControllerNoAllocation, TickAndCommandsDoNotAllocate) {
  FlightController fc;
  ASSERT_TRUE(fc.configure(ControlParams{}).ok());
  fc.start(Route{0.0f, 0.0f, 5.0f, 0.0f}, 0.0f, 0.0f);
  SensorInput in;
  in.accel = Vec3f{0.0f, 0.0f, 9.81f};
  const long before = g_allocations.load();
  for (int k = 0; k < 5000; ++k) {
    in.new_sonar = (k % 10) == 0;
    in.sonar_m = 1.0f;
    in.new_flow = (k % 5) == 0;
    in.flow_x = 0.5f;
    in.new_command = (k % 17) == 0;
    in.command = (k % 34) == 0 ? lgmd::Command::avoid : lgmd::Command::slowdown;
    const ControlOutput out = fc.tick(in);
    for (float m : out.mixer.motors) ASSERT_TRUE(m >= 0.0f && m <= 1.0f);
  }
  EXPECT_EQ(g_allocations.load(), before);
  EXPECT_EQ(fc.ticks(), 5000u);
}

}  // namespace
}  // namespace lgmd::control
