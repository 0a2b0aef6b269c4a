#pragma once

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include "IGTL/MessageCodec.h"

namespace emtrust {

// Buffers for encoded messages that come back for reuse once every holder has let go (the
// server's queues, after the last client has sent one): a video frame is megabytes, and a buffer
// allocated afresh 25 times a second costs its page faults each time. Thread-safe: buffers are
// taken on the pipeline's thread and released on the server's.
class BufferPool : public std::enable_shared_from_this<BufferPool> {
 public:
  // At most `maxKept` free buffers are kept; more are freed.
  static std::shared_ptr<BufferPool> Create(std::size_t maxKept = 16);

  // An empty buffer, with the capacity of its earlier use, that returns here when released (or
  // is freed, if the pool is gone by then).
  std::shared_ptr<Bytes> Take();
  // A buffer of `size` bytes to be written over (received into): what they hold is left from
  // its earlier use, and only bytes beyond that use's size are zeroed. Of the free buffers it
  // takes one at least that long where it can.
  std::shared_ptr<Bytes> TakeSized(std::size_t size);

 private:
  explicit BufferPool(std::size_t maxKept) : maxKept_(maxKept) {}
  std::shared_ptr<Bytes> TakeAsItWas(std::size_t size);
  void Give(Bytes* buffer);

  std::mutex mutex_;
  std::vector<std::unique_ptr<Bytes>> free_;
  std::size_t maxKept_;
};

}  // namespace emtrust
