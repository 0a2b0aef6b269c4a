#include "IO/Sequence/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace emtrust::sequence_internal {

AtomicFile::AtomicFile(std::string path)
    : path_(std::move(path)), temporaryPath_(path_ + ".partial") {
  file_ = std::fopen(temporaryPath_.c_str(), "wb");
  if (file_ == nullptr) Fail("cannot create");
}

AtomicFile::~AtomicFile() {
  if (file_ != nullptr) {
    std::fclose(file_);
    std::remove(temporaryPath_.c_str());
  }
}

void AtomicFile::Write(const void* data, std::size_t size) {
  if (size > 0 && std::fwrite(data, 1, size, file_) != size) Fail("cannot write");
}

void AtomicFile::CopyFrom(std::FILE* source) {
  if (std::fseek(source, 0, SEEK_SET) != 0) Fail("cannot read the data file for");
  std::vector<char> chunk(1 << 20);
  std::size_t got = 0;
  while ((got = std::fread(chunk.data(), 1, chunk.size(), source)) > 0) Write(chunk.data(), got);
  if (std::ferror(source)) Fail("cannot read the data file for");
}

void AtomicFile::CopyPrefix(std::FILE* source, std::uint64_t bytes) {
  if (std::fflush(file_) != 0) Fail("cannot write");
  const int out = fileno(file_);
  off_t from = 0;
  while (std::uint64_t(from) < bytes) {
    const ssize_t copied = copy_file_range(fileno(source), &from, out, nullptr,
                                           std::size_t(bytes - std::uint64_t(from)), 0);
    if (copied > 0) continue;
    if (copied == 0) Fail("cannot read (the file ended) for");
    if (errno == EINTR) continue;
    // No kernel copy between these files here: through a buffer.
    std::vector<char> chunk(1 << 20);
    while (std::uint64_t(from) < bytes) {
      const ssize_t got =
          pread(fileno(source), chunk.data(),
                std::size_t(std::min<std::uint64_t>(chunk.size(), bytes - from)), from);
      if (got <= 0) Fail("cannot read for");
      if (write(out, chunk.data(), std::size_t(got)) != got) Fail("cannot write");
      from += got;
    }
  }
  if (fseeko(file_, 0, SEEK_END) != 0) Fail("cannot write");
}

void AtomicFile::Commit() {
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!closed || std::rename(temporaryPath_.c_str(), path_.c_str()) != 0) {
    const int error = errno;
    std::remove(temporaryPath_.c_str());
    errno = error;
    Fail("cannot finish");
  }
}

void AtomicFile::Fail(std::string_view what) const {
  throw std::runtime_error(std::string(what) + " " + path_ + ": " + std::strerror(errno));
}

}  // namespace emtrust::sequence_internal
