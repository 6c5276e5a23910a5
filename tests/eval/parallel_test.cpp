// The thread pool runs every task exactly once, on any number of threads, and reports failures.
#include "lgmd/eval/parallel.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace lgmd::eval {
namespace {

TEST(ParallelFor, EveryIndexExactlyOnceForAnyJobCount) {
  for (unsigned jobs : {0u, 1u, 2u, 3u, 16u}) {
    std::vector<std::atomic<int>> hits(50);
    parallel_for(hits.size(), jobs, [&](std::size_t k) { hits[k].fetch_add(1); });
    for (std::size_t k = 0; k < hits.size(); ++k) {
      EXPECT_EQ(hits[k].load(), 1) << "index " << k << " jobs " << jobs;
    }
  }
}

TEST(ParallelFor, ZeroTasksIsANoOp) {
  bool called = false;
  parallel_for(0, 4, [&](std::size_t) { called = true; });
  EXPECT_FALSE(called);
}

TEST(ParallelFor, RunsTheRestAndRethrowsTheFirstFailureByIndex) {
  std::atomic<int> done{0};
  try {
    parallel_for(20, 4, [&](std::size_t k) {
      done.fetch_add(1);
      if (k == 7 || k == 13) {
        throw std::runtime_error("task " + std::to_string(k));
      }
    });
    ADD_FAILURE() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "task 7");
  }
  EXPECT_EQ(done.load(), 20);
}

TEST(ParallelFor, DefaultJobsIsPositive) {
  EXPECT_GE(default_jobs(), 1u);
}

}  // namespace
}  // namespace lgmd::eval
