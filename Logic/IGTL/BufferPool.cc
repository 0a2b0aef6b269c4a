#include "IGTL/BufferPool.h"

namespace emtrust {

std::shared_ptr<BufferPool> BufferPool::Create(std::size_t maxKept) {
  return std::shared_ptr<BufferPool>(new BufferPool(maxKept));
}

std::shared_ptr<Bytes> BufferPool::Take() {
  std::shared_ptr<Bytes> buffer = TakeAsItWas(0);
  buffer->clear();
  return buffer;
}

std::shared_ptr<Bytes> BufferPool::TakeSized(std::size_t size) {
  std::shared_ptr<Bytes> buffer = TakeAsItWas(size);
  buffer->resize(size);
  return buffer;
}

// With `size` 0 the free buffer released last; else the smallest of those at least `size` long
// (B-scans and video frames take turns in one pool: each gets one of its own size back), or the
// longest.
std::shared_ptr<Bytes> BufferPool::TakeAsItWas(std::size_t size) {
  std::unique_ptr<Bytes> buffer;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto fits = [size](const std::unique_ptr<Bytes>& b) { return b->size() >= size; };
    auto best = free_.empty() ? free_.end() : free_.end() - 1;
    for (auto it = free_.begin(); size > 0 && it != free_.end(); ++it) {
      const bool better = fits(*it) ? !fits(*best) || (*it)->size() < (*best)->size()
                                    : !fits(*best) && (*it)->size() > (*best)->size();
      if (better) best = it;
    }
    if (best != free_.end()) {
      buffer = std::move(*best);
      free_.erase(best);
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
