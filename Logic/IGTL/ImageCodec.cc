#include <igtlImageMessage.h>
#include <igtl_image.h>

#include <cmath>

#include "Core/Geometry/InputError.h"
#include "IGTL/CodecDetail.h"

// Origin convention. igtl::ImageMessage keeps one 4x4 matrix: SetMatrix() takes unit direction
// vectors of the i, j, k pixel axes in columns 0-2 and the origin in column 3 (SetOrigin() sets
// only that column), and SetSpacing() the pixel size; packing multiplies the directions by the
// spacing, unpacking divides it out again. The OpenIGTLink IMAGE origin is the centre of the
// image, not its first pixel: PlusServer sends, and Slicer's OpenIGTLinkIF expects, the first
// pixel's centre shifted by (size − 1) / 2 pixels along each axis. Our ImageMessage keeps the
// first pixel's centre as origin, so the codec adds that half extent on encode and removes it on
// decode; a depth of one pixel shifts nothing along k.

namespace emtrust::codec_detail {

namespace {

Eigen::Vector3d HalfExtent_mm(int width, int height, const Eigen::Vector3d& spacing_mm) {
  return {0.5 * (width - 1) * spacing_mm.x(), 0.5 * (height - 1) * spacing_mm.y(), 0.0};
}

void RequireEncodable(const ImageMessage& image) {
  const std::string source = "IGTL IMAGE '" + image.deviceName + "'";
  if (image.width < 1 || image.width > 65535 || image.height < 1 || image.height > 65535) {
    throw InputError(source, "size", "1 to 65535 pixels per side",
                     std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  const std::size_t expected =
      static_cast<std::size_t>(image.width) * image.height * ComponentCount(image.format);
  if (image.pixels.size() != expected) {
    throw InputError(source, "pixels", ByteCount(expected), ByteCount(image.pixels.size()));
  }
  if (!image.spacing_mm.allFinite() || (image.spacing_mm.array() <= 0.0).any()) {
    throw InputError(source, "spacing", "positive finite millimetres", "another value");
  }
}

// The image header fields this codec supports: 8-bit unsigned, 1 or 3 components, one slice,
// no sub-volume. Returns an empty field name when all hold.
std::string UnsupportedLayout(igtl::ImageMessage* wire, std::string* expected, std::string* got) {
  int size[3];
  int subSize[3];
  int subOffset[3];
  wire->GetDimensions(size);
  wire->GetSubVolume(subSize, subOffset);
  if (wire->GetScalarType() != igtl::ImageMessage::TYPE_UINT8) {
    *expected = "3 (uint8)";
    *got = std::to_string(wire->GetScalarType());
    return "scalar type";
  }
  if (wire->GetNumComponents() != 1 && wire->GetNumComponents() != 3) {
    *expected = "1 (grayscale) or 3 (RGB)";
    *got = std::to_string(wire->GetNumComponents());
    return "components";
  }
  if (size[0] < 1 || size[1] < 1 || size[2] != 1) {
    *expected = "a 2D image (width x height x 1)";
    *got = std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" + std::to_string(size[2]);
    return "dimensions";
  }
  for (int a = 0; a < 3; ++a) {
    if (subSize[a] != size[a] || subOffset[a] != 0) {
      *expected = "the whole image";
      *got = "a sub-volume";
      return "sub-volume";
    }
  }
  return {};
}

}  // namespace

DecodeResult DecodeImage(const Body& body, const DecodeLimits& limits) {
  // igtl::ImageMessage reads its 72-byte image header without looking at the body size.
  if (body.size < IGTL_IMAGE_HEADER_SIZE) {
    return ContentError(body, "body size", "at least " + ByteCount(IGTL_IMAGE_HEADER_SIZE),
                        ByteCount(body.size));
  }
  igtl::ImageMessage::Pointer wire = igtl::ImageMessage::New();
  if (!UnpackWithCrc(body, wire)) return CrcError(body);
  std::string expected;
  std::string got;
  if (const std::string field = UnsupportedLayout(wire.GetPointer(), &expected, &got);
      !field.empty()) {
    return ContentError(body, field, expected, got);
  }
  ImageMessage image;
  int size[3];
  wire->GetDimensions(size);
  image.width = size[0];
  image.height = size[1];
  image.format = wire->GetNumComponents() == 3 ? PixelFormat::kRgb8 : PixelFormat::kGray8;
  // The pixel data must fill the rest of the body exactly; the library never checks.
  const std::size_t pixelBytes =
      static_cast<std::size_t>(image.width) * image.height * ComponentCount(image.format);
  if (body.size - IGTL_IMAGE_HEADER_SIZE != pixelBytes) {
    return ContentError(body, "pixel data",
                        ByteCount(pixelBytes) + " for " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + "x" +
                            std::to_string(ComponentCount(image.format)),
                        ByteCount(body.size - IGTL_IMAGE_HEADER_SIZE));
  }
  float spacing[3];
  wire->GetSpacing(spacing);
  image.spacing_mm = Eigen::Vector3f(spacing[0], spacing[1], spacing[2]).cast<double>();
  if (!image.spacing_mm.allFinite() || (image.spacing_mm.array() <= 0.0).any()) {
    return ContentError(body, "spacing", "positive finite millimetres", "a zero or NaN axis");
  }
  igtl::Matrix4x4 m;
  wire->GetMatrix(m);
  Eigen::Matrix4d centreToReference;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) centreToReference(r, c) = m[r][c];
  }
  RigidCheck check;
  Rigid3 rigid;
  if (!centreToReference.allFinite() ||
      !TryMakeRigid(centreToReference, limits.rigid, &rigid, &check)) {
    return ContentError(body, "matrix", "a finite rigid orientation and origin",
                        centreToReference.allFinite() ? Describe(check, limits.rigid)
                                                      : std::string("non-finite values"));
  }
  image.imageToReference = rigid;
  image.imageToReference.translation() -=
      rigid.linear() * HalfExtent_mm(image.width, image.height, image.spacing_mm);
  const auto* pixels = static_cast<const std::uint8_t*>(wire->GetScalarPointer());
  image.pixels.assign(pixels, pixels + pixelBytes);
  image.deviceName = body.info.deviceName;
  image.timestamp_s = body.timestamp_s;
  return Message(std::move(image));
}

Bytes EncodeImage(const ImageMessage& image) {
  RequireEncodable(image);
  igtl::ImageMessage::Pointer wire = igtl::ImageMessage::New();
  wire->SetDimensions(image.width, image.height, 1);
  wire->SetSpacing(static_cast<float>(image.spacing_mm.x()),
                   static_cast<float>(image.spacing_mm.y()),
                   static_cast<float>(image.spacing_mm.z()));
  wire->SetScalarTypeToUint8();
  wire->SetNumComponents(ComponentCount(image.format));
  const Eigen::Vector3d centre =
      image.imageToReference * HalfExtent_mm(image.width, image.height, image.spacing_mm);
  igtl::Matrix4x4 m;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      const double value =
          c < 3 ? (r < 3 ? image.imageToReference.linear()(r, c) : 0.0) : (r < 3 ? centre(r) : 1.0);
      m[r][c] = static_cast<float>(value);
    }
  }
  wire->SetMatrix(m);
  wire->AllocateScalars();
  std::memcpy(wire->GetScalarPointer(), image.pixels.data(), image.pixels.size());
  return PackToBytes(wire.GetPointer(), image.deviceName, image.timestamp_s);
}

}  // namespace emtrust::codec_detail
