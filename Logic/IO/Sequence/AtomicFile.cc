#include "IO/Sequence/AtomicFile.h"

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
