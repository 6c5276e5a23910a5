// For the test binaries whose core is built for one instruction set (LGMD_TEST_ARCH, tests/core/CMakeLists.txt):
// every test skips where the CPU lacks it.
#pragma once

#include <gtest/gtest.h>

#if defined(LGMD_TEST_ARCH)
namespace lgmd::test {

class RequiresArch : public testing::Environment {
 public:
  void SetUp() override {
    if (!__builtin_cpu_supports(LGMD_TEST_ARCH)) {
      GTEST_SKIP() << "this CPU is not " LGMD_TEST_ARCH;
    }
  }
};

// One per binary: each includes this header from one test file only.
inline testing::Environment* const kRequiresArch = testing::AddGlobalTestEnvironment(new RequiresArch);

}  // namespace lgmd::test
#endif
