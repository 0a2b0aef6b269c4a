#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "IGTL/Devices/DeviceSource.h"
#include "IGTL/Messages.h"

namespace emtrust {

// The IMAGE message PlusServer makes of a frame and its image-to-reference matrix.
//
// What PLUS does, read from PlusLib (vtkPlusIgtlMessageFactory::PackImageMessage,
// vtkPlusIgtlMessageCommon::PackImageMessage) and OpenIGTLinkIO's
// igtlioImageConverter::VTKTransformToIGTLImage:
// - the device name is "<Name>_<EmbeddedTransformToFrame>", e.g. "Image_Reference";
// - the frame's own pixel grid has unit spacing and zero origin, so the columns of the wire
//   matrix are those of ImageToReference (whose calibration carries the pixel size), and a
//   receiver that splits them into unit directions and norms (igtl::ImageMessage does) reads
//   the pixel size as the spacing;
// - the origin on the wire is the image centre: ImageToReference applied to pixel
//   ((width − 1) / 2, (height − 1) / 2, 0);
// - the scalar type and components are the frame's (8-bit grey for a B-scan), and the
//   timestamp is the frame's, in UTC seconds.
// Our ImageMessage holds the same thing as unit directions, spacing and the first pixel's
// centre; the codec moves the origin to the centre on the wire.
//
// Returns nullopt unless `imageToReference` is a rotation (or a mirroring) times a positive
// pixel size per axis plus a translation; the caller reports or skips that.
std::optional<ImageMessage> MakePlusImageMessage(const std::string& deviceName,
                                                 const DeviceImage& image,
                                                 const Eigen::Matrix4d& imageToReference,
                                                 double timestamp_s);

}  // namespace emtrust
