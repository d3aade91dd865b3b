#include "texel/pipeline/thread_pool.hpp"

#include <algorithm>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace texel {

ThreadPool::ThreadPool(int threads) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  shares_ = std::make_unique<Share[]>(size_t(threads));
  for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::run(size_t i) {
  try {
    (*job_)(i);
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (!error_) error_ = std::current_exception();
    failed_.store(true, std::memory_order_relaxed);
  }
}

// A job may write with streaming stores (a draw's tiles, tile_buffer.cpp), which x86 does not
// order with the thread's other stores: each thread fences its own once its part is done, so
// that they are visible to every thread once parallelFor returns (one fence a thread and
// loop; a fence after every tile made `plane` 4 % slower at one thread).
namespace {
void fenceStreamingStores() {
#if defined(__SSE2__)
  _mm_sfence();
#endif
}
}  // namespace

void ThreadPool::runIndices(int self) {
  if (schedule_ == Schedule::Shared) {
    while (!failed_.load(std::memory_order_relaxed)) {
      const size_t i = next_.fetch_add(1, std::memory_order_relaxed);
      if (i >= count_) break;
      run(i);
    }
    fenceStreamingStores();
    return;
  }
  // ByThread: this thread's own share a sixteenth of what is left at a time, then each other
  // share's leftovers one at a time. (Each claim's locked add waits for the thread's
  // streaming stores to drain: claims of several tiles at once made `plane` 1.5 % faster at
  // two threads; a quarter at a time, 1.5-3 % slower on `envmap` and `bump`, whose tiles'
  // costs differ more, by the time the other thread waited at the end.)
  const int threads = size();
  for (int k = 0; k < threads; ++k) {
    Share& share = shares_[size_t((self + k) % threads)];
    size_t seen = share.next.load(std::memory_order_relaxed);  // what this thread claimed up to
    while (!failed_.load(std::memory_order_relaxed)) {
      const size_t chunk = k == 0 && share.end > seen ? std::max<size_t>(1, (share.end - seen) / 16) : 1;
      const size_t i = share.next.fetch_add(chunk, std::memory_order_relaxed);
      if (i >= share.end) break;
      seen = std::min(share.end, i + chunk);
      for (size_t j = i; j < seen && !failed_.load(std::memory_order_relaxed); ++j) run(j);
    }
  }
  fenceStreamingStores();
}

void ThreadPool::workerLoop(int self) {
  size_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    runIndices(self);
    {
      std::lock_guard lock(mutex_);
      if (--busy_ == 0) done_.notify_all();
    }
  }
}

void ThreadPool::parallelFor(size_t count, const std::function<void(size_t)>& fn, Schedule schedule) {
  if (count == 0) return;
  if (workers_.empty() || count == 1) {
    for (size_t i = 0; i < count; ++i) fn(i);
    fenceStreamingStores();
    return;
  }
  {
    std::lock_guard lock(mutex_);
    job_ = &fn;
    count_ = count;
    schedule_ = schedule;
    next_.store(0, std::memory_order_relaxed);
    const size_t threads = size_t(size());
    for (size_t k = 0; k < threads; ++k) {  // share k: [count k / threads, count (k + 1) / threads)
      shares_[k].next.store(count * k / threads, std::memory_order_relaxed);
      shares_[k].end = count * (k + 1) / threads;
    }
    failed_.store(false, std::memory_order_relaxed);
    error_ = nullptr;
    busy_ = int(workers_.size());  // every worker takes part in every generation
    ++generation_;
  }
  wake_.notify_all();
  runIndices(0);
  std::exception_ptr error;
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [&] { return busy_ == 0; });
    job_ = nullptr;
    error = error_;
    error_ = nullptr;
  }
  if (error) std::rethrow_exception(error);
}

}  // namespace texel
