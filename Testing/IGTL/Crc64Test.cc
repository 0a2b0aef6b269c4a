// Crc64 and both of its ways (slicing by eight, carry-less folding) held to OpenIGTLink's own
// byte-wise crc64: every length up to 4096 bytes, unaligned starts, random start values, whole
// video frames, and sums continued across a split.
#include <gtest/gtest.h>
#include <igtl_util.h>

#include <random>

#include "IGTL/Crc64.h"
#include "IGTL/MessageCodec.h"

namespace emtrust {
namespace {

using CrcFunction = std::uint64_t (*)(const std::uint8_t*, std::size_t, std::uint64_t);

struct Way {
  const char* name;
  CrcFunction crc;
};

void PrintTo(const Way& way, std::ostream* out) { *out << way.name; }

Bytes RandomBytes(std::size_t size, std::mt19937_64& random) {
  Bytes bytes(size);
  for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(random());
  return bytes;
}

// The library's crc64 takes a non-const pointer but only reads through it.
std::uint64_t LibraryCrc(const std::uint8_t* data, std::size_t size, std::uint64_t start) {
  return crc64(const_cast<std::uint8_t*>(data), size, start);
}

class Crc64Ways : public ::testing::TestWithParam<Way> {};

TEST_P(Crc64Ways, EqualsTheLibrarysCrcForEveryLengthTo4096AndRandomStarts) {
  std::mt19937_64 random(5);
  const Bytes bytes = RandomBytes(4096 + 16, random);
  for (std::size_t size = 0; size <= 4096; ++size) {
    const std::uint8_t* data = bytes.data() + size % 16;  // every alignment in turn
    const std::uint64_t start = random();
    ASSERT_EQ(GetParam().crc(data, size, start), LibraryCrc(data, size, start)) << size;
  }
}

TEST_P(Crc64Ways, EqualsTheLibrarysCrcWithStartsOfAllOnesAndZero) {
  std::mt19937_64 random(6);
  const Bytes bytes = RandomBytes(300, random);
  for (const std::uint64_t start : {std::uint64_t{0}, ~std::uint64_t{0}, std::uint64_t{1} << 63}) {
    for (std::size_t size : {0, 1, 15, 16, 63, 64, 65, 127, 128, 129, 300}) {
      EXPECT_EQ(GetParam().crc(bytes.data(), size, start), LibraryCrc(bytes.data(), size, start))
          << size;
    }
  }
}

TEST_P(Crc64Ways, EqualsTheLibrarysCrcOnWholeFrames) {
  std::mt19937_64 random(7);
  // An 820×616 B-scan, a 1080p RGB frame, and lengths just off a multiple of 64.
  for (std::size_t size : {std::size_t{820 * 616}, std::size_t{1920 * 1080 * 3},
                           std::size_t{(1 << 20) + 63}, std::size_t{(1 << 20) + 1}}) {
    const Bytes bytes = RandomBytes(size, random);
    const std::uint64_t start = random();
    EXPECT_EQ(GetParam().crc(bytes.data(), size, start), LibraryCrc(bytes.data(), size, start))
        << size;
  }
}

TEST_P(Crc64Ways, SplitAnywhereItContinuesTheSameSum) {
  std::mt19937_64 random(8);
  const Bytes bytes = RandomBytes(1237, random);
  const CrcFunction crc = GetParam().crc;
  const std::uint64_t whole = crc(bytes.data(), bytes.size(), 0);
  for (std::size_t split : {0, 1, 8, 13, 64, 600, 1173, 1237}) {
    const std::uint64_t first = crc(bytes.data(), split, 0);
    EXPECT_EQ(crc(bytes.data() + split, bytes.size() - split, first), whole) << split;
  }
}

std::uint64_t Dispatched(const std::uint8_t* data, std::size_t size, std::uint64_t crc) {
  return Crc64(data, size, crc);
}

INSTANTIATE_TEST_SUITE_P(Crc64, Crc64Ways,
                         ::testing::Values(Way{"Dispatched", &Dispatched},
                                           Way{"Slicing", &Crc64BySlicing},
                                           Way{"Folding", &Crc64ByFolding}),
                         [](const ::testing::TestParamInfo<Way>& info) { return info.param.name; });

// Where the processor cannot fold, Crc64ByFolding takes the slicing way and the tests above
// hold that twice; this says which was tested.
TEST(Crc64, SaysWhetherThisProcessorFolds) {
  RecordProperty("folding", Crc64ByFoldingAvailable() ? "yes" : "no (slicing only)");
  if (!Crc64ByFoldingAvailable()) GTEST_SKIP() << "no PCLMULQDQ and SSE4.1 here";
}

}  // namespace
}  // namespace emtrust
