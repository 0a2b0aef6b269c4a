#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace emtrust::sequence_internal {

// A file written under a temporary name (path + ".partial") and renamed over `path` by
// Commit(): rename is atomic, so a reader, or a process killed mid-write, sees the old complete
// file or the new complete one, never half of one. Throws std::runtime_error on I/O failure.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // drops the temporary file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void Write(const void* data, std::size_t size);
  void Write(std::string_view text) { Write(text.data(), text.size()); }
  // Appends the contents of the open file `source` from its start.
  void CopyFrom(std::FILE* source);
  // Appends the first `bytes` of the open file `source`, flushed, copied by the kernel.
  void CopyPrefix(std::FILE* source, std::uint64_t bytes);
  void Commit();

 private:
  [[noreturn]] void Fail(std::string_view what) const;

  std::string path_;
  std::string temporaryPath_;
  std::FILE* file_ = nullptr;
};

}  // namespace emtrust::sequence_internal
