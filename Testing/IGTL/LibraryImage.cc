#include "LibraryImage.h"

#include <igtlImageMessage.h>
#include <igtlMessageHeader.h>
#include <igtlTimeStamp.h>

#include <cstring>

namespace emtrust::testing {

Bytes PackedByTheLibrary(const ImageMessage& image) {
  igtl::ImageMessage::Pointer wire = igtl::ImageMessage::New();
  wire->SetDimensions(image.width, image.height, 1);
  wire->SetSpacing(float(image.spacing_mm.x()), float(image.spacing_mm.y()),
                   float(image.spacing_mm.z()));
  wire->SetScalarTypeToUint8();
  wire->SetNumComponents(ComponentCount(image.format));
  // The IMAGE origin is the image centre (ImageCodec.cc).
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

std::vector<std::uint8_t> PixelsUnpackedByTheLibrary(const Bytes& message) {
  igtl::MessageHeader::Pointer header = igtl::MessageHeader::New();
  header->InitPack();
  std::memcpy(header->GetPackPointer(), message.data(), header->GetPackSize());
  header->Unpack();
  igtl::ImageMessage::Pointer wire = igtl::ImageMessage::New();
  wire->SetMessageHeader(header);
  wire->AllocatePack();
  std::memcpy(wire->GetPackBodyPointer(), message.data() + header->GetPackSize(),
              wire->GetPackBodySize());
  if ((wire->Unpack(1) & igtl::MessageHeader::UNPACK_BODY) == 0) return {};
  const auto* pixels = static_cast<const std::uint8_t*>(wire->GetScalarPointer());
  return std::vector<std::uint8_t>(pixels, pixels + wire->GetImageSize());
}

}  // namespace emtrust::testing
