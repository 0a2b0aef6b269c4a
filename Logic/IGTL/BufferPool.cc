#include "IGTL/BufferPool.h"

namespace emtrust {

std::shared_ptr<BufferPool> BufferPool::Create(std::size_t maxKept) {
  return std::shared_ptr<BufferPool>(new BufferPool(maxKept));
}

std::shared_ptr<Bytes> BufferPool::Take() {
  std::shared_ptr<Bytes> buffer = TakeAsItWas();
  buffer->clear();
  return buffer;
}

std::shared_ptr<Bytes> BufferPool::TakeSized(std::size_t size) {
  std::shared_ptr<Bytes> buffer = TakeAsItWas();
  buffer->resize(size);
  return buffer;
}

std::shared_ptr<Bytes> BufferPool::TakeAsItWas() {
  std::unique_ptr<Bytes> buffer;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!free_.empty()) {
      buffer = std::move(free_.back());
      free_.pop_back();
    }
  }
  if (!buffer) buffer = std::make_unique<Bytes>();
  std::weak_ptr<BufferPool> pool = weak_from_this();
  return std::shared_ptr<Bytes>(buffer.release(), [pool](Bytes* released) {
    if (const std::shared_ptr<BufferPool> owner = pool.lock()) {
      owner->Give(released);
    } else {
      delete released;
    }
  });
}

void BufferPool::Give(Bytes* buffer) {
  std::unique_ptr<Bytes> owned(buffer);
  std::lock_guard<std::mutex> lock(mutex_);
  if (free_.size() < maxKept_) free_.push_back(std::move(owned));
}

}  // namespace emtrust
