#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include "IO/Sequence/Sequence.h"

namespace emtrust::testing {

// A recording with everything a frame can carry: three transforms with full-precision random
// poses (one INVALID with NaN and -0 in its matrix, one MISSING every third frame), timestamps
// with many digits, frame numbers, image status, custom fields, and pixels that differ per
// frame. Transforms and fields are in name order, as a written file gives them back, and the
// header holds the fields PLUS always writes. Seeded.
Sequence MakeTestSequence(const ImageGeometry& geometry, std::size_t frameCount,
                          std::uint32_t seed);

// 8-bit grey frames of `width` x `height`.
ImageGeometry GreyGeometry(std::size_t width, std::size_t height);

// Whether two sequences hold the same content, bit for bit (NaN equals NaN, -0 differs from 0);
// otherwise says where they first differ. Header fields are compared by name, not order: each
// format writes them in its own PLUS order.
::testing::AssertionResult SameSequence(const Sequence& expected, const Sequence& actual);

// Whether reading `path` throws InputError whose message names `path` and holds every phrase.
::testing::AssertionResult ReadFailsWith(const std::string& path,
                                         std::initializer_list<std::string_view> phrases);

std::string ReadFileBytes(const std::string& path);
void WriteFileBytes(const std::string& path, std::string_view bytes);

// Replaces the first occurrence of `from`; fails the test when there is none.
std::string ReplacedOnce(std::string text, std::string_view from, std::string_view to);

// A fresh directory under the system's temporary folder, removed with everything in it.
class TemporaryFolder {
 public:
  TemporaryFolder();
  ~TemporaryFolder();
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  std::string Path(std::string_view fileName) const { return path_ + "/" + std::string(fileName); }

 private:
  std::string path_;
};

}  // namespace emtrust::testing
