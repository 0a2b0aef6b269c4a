// The IMAGE codec lays out its bytes with OpenIGTLink's C layer and its own CRC (ImageCodec.cc);
// here they are held to the library's C++ message class (the CRC alone: Crc64Test.cc).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "IGTL/BufferPool.h"
#include "IGTL/MessageCodec.h"
#include "LibraryImage.h"

namespace emtrust {
namespace {

using testing::PackedByTheLibrary;
using testing::PixelsUnpackedByTheLibrary;

Bytes RandomBytes(std::size_t size, std::mt19937_64& random) {
  Bytes bytes(size);
  for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(random());
  return bytes;
}

ImageMessage RandomImage(PixelFormat format, int width, int height, std::mt19937_64& random) {
  ImageMessage image;
  image.deviceName = "Video_Video";
  image.timestamp_s = 1797299534.4597 + double(random() % 1000) * 1e-3;
  image.format = format;
  image.width = width;
  image.height = height;
  image.spacing_mm = {0.08, 0.11, 1.0};
  image.imageToReference = MakeRigid(Eigen::Quaterniond(0.8, -0.2, 0.5, 0.1).normalized(),
                                     Eigen::Vector3d(12.0, -7.5, 140.25));
  image.pixels = RandomBytes(std::size_t(width) * height * ComponentCount(format), random);
  return image;
}

TEST(ImageWire, EncodedBytesAreTheLibrarysOwn) {
  std::mt19937_64 random(7);
  for (const PixelFormat format : {PixelFormat::kGray8, PixelFormat::kRgb8}) {
    for (const auto& [width, height] : {std::pair{1, 1}, {7, 5}, {820, 616}}) {
      const ImageMessage image = RandomImage(format, width, height, random);
      EXPECT_EQ(Encode(image), PackedByTheLibrary(image)) << width << "x" << height;
    }
  }
}

TEST(ImageWire, WhatTheLibraryPacksDecodesToTheImage) {
  std::mt19937_64 random(8);
  const ImageMessage image = RandomImage(PixelFormat::kRgb8, 33, 17, random);
  const Bytes bytes = PackedByTheLibrary(image);
  const DecodeResult result = Decode(bytes.data(), bytes.size());
  ASSERT_TRUE(result.ok()) << result.error().Describe();
  const auto& decoded = std::get<ImageMessage>(result.message());
  EXPECT_EQ(decoded.pixels, image.pixels);
  EXPECT_EQ(PixelsUnpackedByTheLibrary(Encode(image)), image.pixels);
  EXPECT_EQ(decoded.width, 33);
  EXPECT_NEAR(decoded.timestamp_s, image.timestamp_s, 1e-6);
  EXPECT_TRUE(decoded.spacing_mm.isApprox(image.spacing_mm, 1e-6));
  EXPECT_TRUE(decoded.imageToReference.matrix().isApprox(image.imageToReference.matrix(), 1e-5));
}

TEST(BufferPool, AReleasedBufferIsTakenAgainWithItsCapacity) {
  const std::shared_ptr<BufferPool> pool = BufferPool::Create(1);
  std::shared_ptr<Bytes> first = pool->Take();
  first->resize(1 << 20);
  const std::uint8_t* data = first->data();
  std::shared_ptr<Bytes> second = pool->Take();
  EXPECT_NE(second.get(), first.get()) << "a buffer in use is never handed out twice";
  first.reset();
  second.reset();  // beyond maxKept: freed
  const std::shared_ptr<Bytes> again = pool->Take();
  EXPECT_TRUE(again->empty());
  EXPECT_GE(again->capacity(), std::size_t(1) << 20);
  EXPECT_EQ(again->data(), data);
}

// Received into, a frame-sized buffer taken again at the same size is not zero-filled again (6 MB
// of memset per 1080p frame); only what it grows by is.
TEST(BufferPool, ABufferTakenSizedKeepsItsEarlierBytesAndZeroesItsGrowth) {
  const std::shared_ptr<BufferPool> pool = BufferPool::Create(1);
  std::shared_ptr<Bytes> first = pool->TakeSized(1000);
  ASSERT_EQ(first->size(), 1000u);
  std::fill(first->begin(), first->end(), std::uint8_t{7});
  first.reset();
  const std::shared_ptr<Bytes> again = pool->TakeSized(1500);
  EXPECT_EQ(std::count(again->begin(), again->begin() + 1000, 7), 1000) << "not zeroed again";
  EXPECT_EQ(std::count(again->begin() + 1000, again->end(), 0), 500) << "its growth is";
}

// Frames of two sizes taking turns each get a buffer of their own size back: no zeroing.
TEST(BufferPool, ABufferTakenSizedIsOneOfItsSizeWhenThePoolHasOne) {
  const std::shared_ptr<BufferPool> pool = BufferPool::Create(4);
  std::shared_ptr<Bytes> large = pool->TakeSized(6000);
  std::shared_ptr<Bytes> small = pool->TakeSized(500);
  const Bytes* largeAddress = large.get();
  const Bytes* smallAddress = small.get();
  large.reset();
  small.reset();  // released last: Take() would give this one
  EXPECT_EQ(pool->TakeSized(6000).get(), largeAddress);
  EXPECT_EQ(pool->TakeSized(400).get(), smallAddress);
  EXPECT_EQ(pool->TakeSized(9000).get(), largeAddress) << "none fits: the longest";
}

// A buffer in a server's queue must not keep its pool (and the sink that owns it) alive; released
// after the pool is gone, it is simply freed.
TEST(BufferPool, ABufferDoesNotKeepItsPoolAlive) {
  std::shared_ptr<BufferPool> pool = BufferPool::Create();
  const std::weak_ptr<BufferPool> watch = pool;
  std::shared_ptr<Bytes> buffer = pool->Take();
  buffer->assign(10, 1);
  pool.reset();
  EXPECT_TRUE(watch.expired());
  buffer.reset();
}

}  // namespace
}  // namespace emtrust
