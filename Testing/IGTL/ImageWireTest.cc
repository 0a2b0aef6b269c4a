// The IMAGE codec lays out its bytes with OpenIGTLink's C layer and its own CRC (ImageCodec.cc);
// here both are held to the library's C++ message class and byte-wise crc64.
#include <gtest/gtest.h>
#include <igtlImageMessage.h>
#include <igtlTimeStamp.h>
#include <igtl_util.h>

#include <random>

#include "IGTL/Crc64.h"
#include "IGTL/MessageCodec.h"

namespace emtrust {
namespace {

Bytes RandomBytes(std::size_t size, std::mt19937_64& random) {
  Bytes bytes(size);
  for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>(random());
  return bytes;
}

TEST(Crc64, EqualsTheLibrarysCrcForEveryLengthAndStart) {
  std::mt19937_64 random(5);
  for (std::size_t size : {0, 1, 7, 8, 9, 15, 16, 17, 63, 64, 65, 1000, 1 << 20}) {
    Bytes bytes = RandomBytes(size, random);
    const std::uint64_t start = random();
    EXPECT_EQ(Crc64(bytes.data(), size, start), crc64(bytes.data(), size, start)) << size;
  }
}

TEST(Crc64, SplitAnywhereItContinuesTheSameSum) {
  std::mt19937_64 random(6);
  const Bytes bytes = RandomBytes(1237, random);
  const std::uint64_t whole = Crc64(bytes.data(), bytes.size());
  for (std::size_t split : {0, 1, 8, 13, 600, 1237}) {
    const std::uint64_t first = Crc64(bytes.data(), split);
    EXPECT_EQ(Crc64(bytes.data() + split, bytes.size() - split, first), whole) << split;
  }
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

// The same image through igtl::ImageMessage, as the codec packed it before and as PLUS does.
Bytes PackedByTheLibrary(const ImageMessage& image) {
  igtl::ImageMessage::Pointer wire = igtl::ImageMessage::New();
  wire->SetDimensions(image.width, image.height, 1);
  wire->SetSpacing(float(image.spacing_mm.x()), float(image.spacing_mm.y()),
                   float(image.spacing_mm.z()));
  wire->SetScalarTypeToUint8();
  wire->SetNumComponents(ComponentCount(image.format));
  const Eigen::Vector3d centre =
      image.imageToReference * Eigen::Vector3d(0.5 * (image.width - 1) * image.spacing_mm.x(),
                                               0.5 * (image.height - 1) * image.spacing_mm.y(),
                                               0.0);
  igtl::Matrix4x4 m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      m[r][c] = float(c < 3 ? (r < 3 ? image.imageToReference.linear()(r, c) : 0.0)
                            : (r < 3 ? centre(r) : 1.0));
    }
  }
  wire->SetMatrix(m);
  wire->AllocateScalars();
  std::memcpy(wire->GetScalarPointer(), image.pixels.data(), image.pixels.size());
  wire->SetDeviceName(image.deviceName.c_str());
  igtl::TimeStamp::Pointer stamp = igtl::TimeStamp::New();
  stamp->SetTime(image.timestamp_s);
  wire->SetTimeStamp(stamp);
  wire->Pack();
  const auto* packed = static_cast<const std::uint8_t*>(wire->GetPackPointer());
  return Bytes(packed, packed + wire->GetPackSize());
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
  EXPECT_EQ(decoded.width, 33);
  EXPECT_NEAR(decoded.timestamp_s, image.timestamp_s, 1e-6);
  EXPECT_TRUE(decoded.spacing_mm.isApprox(image.spacing_mm, 1e-6));
  EXPECT_TRUE(decoded.imageToReference.matrix().isApprox(image.imageToReference.matrix(), 1e-5));
}

}  // namespace
}  // namespace emtrust
