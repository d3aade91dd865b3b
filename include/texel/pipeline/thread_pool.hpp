// texel/pipeline/thread_pool.hpp — persistent worker threads that share out tiles.
//
// parallelFor hands out indices one at a time; which thread runs an index never changes the
// result, because a tile is written by exactly one thread and its triangles are processed in
// submission order.
//
// Where one loop's indices write what the next loop's same indices read (a draw's vertex
// stage, then its primitive assembly), Schedule::ByThread keeps that data on one core: each
// thread starts on a contiguous share of the indices, the same share for the same count on
// every call, and only once its own share is done takes what is left of the others'. Handed
// out one at a time instead, half of a core's writes land on lines that the other core
// wrote or read last; where the cores share no cache (the 2-core development VM at times),
// the vertex stage of `cubes` (153,600 vertices) then took as long on two threads as on one
// (2.3 against 2.5 ms; 1.4 ms by thread). A draw's tiles go ByThread too: each thread starts
// on a band of the framebuffer of its own, the counter's cache line no longer passes between
// the cores for every tile, and the leftovers, taken one at a time from the other shares,
// keep the threads busy where the tiles' costs differ (round 19, at two threads: `cubes`
// 1.4-1.6 % and `envmap` 0.7-1.1 % faster, `plane` and `bump` 0-2 %). A thread claims its own
// share a sixteenth of what is left at a time, the others' leftovers one at a time.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace texel {

// How parallelFor shares out its indices (see the file comment).
enum class Schedule {
  Shared,    // one at a time, to whichever thread asks next
  ByThread,  // thread k's contiguous share first, then the others' leftovers
};

class ThreadPool {
 public:
  // threads <= 0: one per hardware thread.
  explicit ThreadPool(int threads = 0);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int size() const { return int(workers_.size()) + 1; }  // the calling thread works too

  // Calls fn(i) for every i in [0, count), spread over the threads as `schedule` says;
  // returns when all are done. The first exception thrown by fn is rethrown here. What fn
  // writes with streaming stores is visible to every thread once it returns: each thread
  // fences its own after its part.
  void parallelFor(size_t count, const std::function<void(size_t)>& fn, Schedule schedule = Schedule::Shared);

 private:
  // Share k of a ByThread loop: indices [next, end), next taken by fetch_add. On a cache line
  // of its own, so that the threads' counters do not share one.
  struct alignas(64) Share {
    std::atomic<size_t> next{0};
    size_t end = 0;
  };
  void workerLoop(int self);
  void runIndices(int self);
  void run(size_t i);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(size_t)>* job_ = nullptr;
  size_t count_ = 0;
  std::atomic<size_t> next_{0};
  Schedule schedule_ = Schedule::Shared;
  std::unique_ptr<Share[]> shares_;  // size() of them, the calling thread's first
  std::atomic<bool> failed_{false};
  size_t generation_ = 0;
  int busy_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace texel
