#include <igtl_image.h>

#include <cmath>
#include <cstring>

#include "Core/Geometry/InputError.h"
#include "IGTL/CodecDetail.h"
#include "IGTL/Crc64.h"
#include "IGTL/IgtlCompat.h"

// Origin convention. The IMAGE header's matrix holds the unit direction vectors of the i, j, k
// pixel axes scaled by the pixel size, and an origin (igtl_image_set_matrix / get_matrix take
// them apart). That origin is the centre of the image, not its first pixel: PlusServer sends,
// and Slicer's OpenIGTLinkIF expects, the first pixel's centre shifted by (size − 1) / 2 pixels
// along each axis. Our ImageMessage keeps the first pixel's centre as origin, so the codec adds
// that half extent on encode and removes it on decode; a depth of one pixel shifts nothing
// along k.

namespace emtrust::codec_detail {

namespace {

Eigen::Vector3d HalfExtent_mm(int width, int height, const Eigen::Vector3d& spacing_mm) {
  return {0.5 * (width - 1) * spacing_mm.x(), 0.5 * (height - 1) * spacing_mm.y(), 0.0};
}

void RequireEncodable(const ImageMessage& image, std::size_t pixelBytes) {
  const std::string source = "IGTL IMAGE '" + image.deviceName + "'";
  if (image.width < 1 || image.width > 65535 || image.height < 1 || image.height > 65535) {
    throw InputError(source, "size", "1 to 65535 pixels per side",
                     std::to_string(image.width) + "x" + std::to_string(image.height));
  }
  const std::size_t expected =
      static_cast<std::size_t>(image.width) * image.height * ComponentCount(image.format);
  if (pixelBytes != expected) {
    throw InputError(source, "pixels", ByteCount(expected), ByteCount(pixelBytes));
  }
  if (!image.spacing_mm.allFinite() || (image.spacing_mm.array() <= 0.0).any()) {
    throw InputError(source, "spacing", "positive finite millimetres", "another value");
  }
}

// The image header fields this codec supports: 8-bit unsigned, 1 or 3 components, one slice,
// no sub-volume. Returns an empty field name when all hold.
std::string UnsupportedLayout(const igtl_image_header& header, std::string* expected,
                              std::string* got) {
  if (header.scalar_type != IGTL_IMAGE_STYPE_TYPE_UINT8) {
    *expected = "3 (uint8)";
    *got = std::to_string(header.scalar_type);
    return "scalar type";
  }
  if (header.num_components != 1 && header.num_components != 3) {
    *expected = "1 (grayscale) or 3 (RGB)";
    *got = std::to_string(header.num_components);
    return "components";
  }
  const auto* size = header.size;
  if (size[0] < 1 || size[1] < 1 || size[2] != 1) {
    *expected = "a 2D image (width x height x 1)";
    *got = std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" + std::to_string(size[2]);
    return "dimensions";
  }
  for (int a = 0; a < 3; ++a) {
    if (header.subvol_size[a] != size[a] || header.subvol_offset[a] != 0) {
      *expected = "the whole image";
      *got = "a sub-volume";
      return "sub-volume";
    }
  }
  return {};
}

// The pixel frame's orientation and the image centre as the header's matrix holds them.
Eigen::Matrix4d CentreToReference(igtl_image_header* header, Eigen::Vector3d* spacing_mm) {
  float spacing[3], origin[3], i[3], j[3], k[3];
  igtl_image_get_matrix(spacing, origin, i, j, k, header);
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r) {
    matrix.row(r) << i[r], j[r], k[r], origin[r];
  }
  *spacing_mm = Eigen::Vector3f(spacing[0], spacing[1], spacing[2]).cast<double>();
  return matrix;
}

}  // namespace

// The IMAGE body is laid out here with OpenIGTLink's C layer (igtl_image_header and its byte
// order and matrix routines) rather than through igtl::ImageMessage, whose Unpack and Pack copy
// the pixels twice and sum them with the library's byte-wise CRC: a 1080p frame is 6 MB a
// second at 25 fps, each way. The bytes are the same (CodecTest checks them against the class).
DecodeResult DecodeImage(const Body& body, const DecodeLimits& limits) {
  if (body.size < IGTL_IMAGE_HEADER_SIZE) {
    return ContentError(body, "body size", "at least " + ByteCount(IGTL_IMAGE_HEADER_SIZE),
                        ByteCount(body.size));
  }
  if (!body.crcChecked && Crc64(body.data, body.size) != body.info.bodyCrc) return CrcError(body);
  igtl_image_header header;
  std::memcpy(&header, body.data, IGTL_IMAGE_HEADER_SIZE);
  igtl_image_convert_byte_order(&header);
  std::string expected;
  std::string got;
  if (const std::string field = UnsupportedLayout(header, &expected, &got); !field.empty()) {
    return ContentError(body, field, expected, got);
  }
  ImageMessage image;
  image.width = header.size[0];
  image.height = header.size[1];
  image.format = header.num_components == 3 ? PixelFormat::kRgb8 : PixelFormat::kGray8;
  // The pixel data must fill the rest of the body exactly.
  const std::size_t pixelBytes =
      static_cast<std::size_t>(image.width) * image.height * ComponentCount(image.format);
  if (body.size - IGTL_IMAGE_HEADER_SIZE != pixelBytes) {
    return ContentError(body, "pixel data",
                        ByteCount(pixelBytes) + " for " + std::to_string(image.width) + "x" +
                            std::to_string(image.height) + "x" +
                            std::to_string(ComponentCount(image.format)),
                        ByteCount(body.size - IGTL_IMAGE_HEADER_SIZE));
  }
  const Eigen::Matrix4d centreToReference = CentreToReference(&header, &image.spacing_mm);
  if (!image.spacing_mm.allFinite() || (image.spacing_mm.array() <= 0.0).any()) {
    return ContentError(body, "spacing", "positive finite millimetres", "a zero or NaN axis");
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
  const std::uint8_t* pixels = body.data + IGTL_IMAGE_HEADER_SIZE;
  image.pixels.assign(pixels, pixels + pixelBytes);
  image.deviceName = body.info.deviceName;
  image.timestamp_s = body.timestamp_s;
  return Message(std::move(image));
}

void EncodeImageInto(const ImageMessage& image, const std::uint8_t* pixels, std::size_t pixelBytes,
                     Bytes* message) {
  RequireEncodable(image, pixelBytes);
  igtl_image_header header{};
  VersionField(header) = IGTL_IMAGE_HEADER_VERSION;
  header.num_components = static_cast<igtl_uint8>(ComponentCount(image.format));
  header.scalar_type = IGTL_IMAGE_STYPE_TYPE_UINT8;
  header.endian = IGTL_IMAGE_ENDIAN_BIG;
  header.coord = IGTL_IMAGE_COORD_RAS;
  const igtl_uint16 size[3] = {static_cast<igtl_uint16>(image.width),
                               static_cast<igtl_uint16>(image.height), 1};
  for (int a = 0; a < 3; ++a) header.size[a] = header.subvol_size[a] = size[a];
  const Eigen::Vector3d centre =
      image.imageToReference * HalfExtent_mm(image.width, image.height, image.spacing_mm);
  float spacing[3], origin[3], axes[3][3];
  for (int r = 0; r < 3; ++r) {
    spacing[r] = static_cast<float>(image.spacing_mm(r));
    origin[r] = static_cast<float>(centre(r));
    for (int c = 0; c < 3; ++c)
      axes[c][r] = static_cast<float>(image.imageToReference.linear()(r, c));
  }
  igtl_image_set_matrix(spacing, origin, axes[0], axes[1], axes[2], &header);
  igtl_image_convert_byte_order(&header);
  message->clear();
  message->reserve(kIgtlHeaderSize + IGTL_IMAGE_HEADER_SIZE + pixelBytes);
  message->resize(kIgtlHeaderSize);
  const auto* headerBytes = reinterpret_cast<const std::uint8_t*>(&header);
  message->insert(message->end(), headerBytes, headerBytes + IGTL_IMAGE_HEADER_SIZE);
  message->insert(message->end(), pixels, pixels + pixelBytes);
  WriteMessageHeader("IMAGE", image.deviceName, image.timestamp_s, message);
}

Bytes EncodeImage(const ImageMessage& image) {
  Bytes message;
  codec_detail::EncodeImageInto(image, image.pixels.data(), image.pixels.size(), &message);
  return message;
}

}  // namespace emtrust::codec_detail
