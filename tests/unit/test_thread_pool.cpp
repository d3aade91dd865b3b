// ThreadPool (pipeline/thread_pool.hpp): parallelFor runs every index of [0, count) exactly
// once, under either schedule and for any count against any number of threads (fewer
// indices than threads, shares of unequal sizes, one index); the first exception an index
// throws is rethrown by parallelFor, and the pool runs the next loop whole afterwards.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <stdexcept>
#include <thread>
#include <vector>

#include "texel/pipeline/thread_pool.hpp"

using namespace texel;

namespace {

// How many times parallelFor ran each index of [0, count).
std::vector<int> runCounts(ThreadPool& pool, size_t count, Schedule schedule) {
  std::unique_ptr<std::atomic<int>[]> runs(new std::atomic<int>[count]());
  pool.parallelFor(count, [&](size_t i) { runs[i].fetch_add(1, std::memory_order_relaxed); }, schedule);
  std::vector<int> out(count);
  for (size_t i = 0; i < count; ++i) out[i] = runs[i].load();
  return out;
}

class ThreadPoolTest : public ::testing::TestWithParam<Schedule> {};

TEST_P(ThreadPoolTest, RunsEveryIndexOnce) {
  for (int threads : {1, 2, 3, 4}) {
    ThreadPool pool(threads);
    ASSERT_EQ(pool.size(), threads);
    for (size_t count : {size_t(1), size_t(2), size_t(3), size_t(5), size_t(7), size_t(64), size_t(1001)}) {
      for (int repeat = 0; repeat < 3; ++repeat) {  // the same loop again: the shares are set afresh
        const std::vector<int> runs = runCounts(pool, count, GetParam());
        for (size_t i = 0; i < count; ++i)
          ASSERT_EQ(runs[i], 1) << "index " << i << " of " << count << " on " << threads << " threads";
      }
    }
  }
}

// Indices that take long enough for every thread to take part, and some of them far longer
// than others, so that a thread done with its share takes the others' leftovers.
TEST_P(ThreadPoolTest, UnevenIndicesAllRunOnce) {
  ThreadPool pool(3);
  const size_t count = 40;
  std::unique_ptr<std::atomic<int>[]> runs(new std::atomic<int>[count]());
  pool.parallelFor(
      count,
      [&](size_t i) {
        if (i < 5) std::this_thread::sleep_for(std::chrono::milliseconds(2));  // the first share is slow
        runs[i].fetch_add(1, std::memory_order_relaxed);
      },
      GetParam());
  for (size_t i = 0; i < count; ++i) EXPECT_EQ(runs[i].load(), 1) << "index " << i;
}

TEST_P(ThreadPoolTest, RethrowsTheFirstErrorAndRunsOnAfterIt) {
  ThreadPool pool(2);
  EXPECT_THROW(pool.parallelFor(
                   100,
                   [](size_t i) {
                     if (i == 37) throw std::runtime_error("index 37");
                   },
                   GetParam()),
               std::runtime_error);
  const std::vector<int> runs = runCounts(pool, 100, GetParam());
  for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i], 1) << "index " << i;
}

INSTANTIATE_TEST_SUITE_P(Schedules, ThreadPoolTest, ::testing::Values(Schedule::Shared, Schedule::ByThread),
                         [](const ::testing::TestParamInfo<Schedule>& p) {
                           return p.param == Schedule::Shared ? "Shared" : "ByThread";
                         });

}  // namespace
