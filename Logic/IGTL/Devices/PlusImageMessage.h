#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "IGTL/Devices/DeviceSource.h"
#include "IGTL/Messages.h"

namespace emtrust {

// The IMAGE message PlusServer makes of a frame and its image-to-reference matrix, as a receiver
// reads it.
//
// What PLUS does, read from PlusLib (vtkPlusIgtlMessageFactory::PackImageMessage,
// vtkPlusIgtlMessageCommon::PackImageMessage), OpenIGTLinkIO's
// igtlioImageConverter::VTKTransformToIGTLImage and OpenIGTLink's igtl_image_set_matrix /
// igtl_image_get_matrix:
// - the device name is "<Name>_<EmbeddedTransformToFrame>", e.g. "Image_Reference";
// - the frame's own pixel grid has unit spacing and zero origin, so the wire's spacing field is
//   1 and its axes are the columns of ImageToReference (whose calibration carries the pixel
//   size), each cast to single precision; the origin is the image centre, ImageToReference
//   applied to pixel ((width − 1) / 2, (height − 1) / 2, 0) in double, then cast to single;
// - a receiver (igtl::ImageMessage, Slicer) splits each float axis into its norm, computed in
//   single precision, as the spacing, and a unit direction. The ImageToReference of a moving
//   probe differs from frame to frame, and so does that norm, in the seventh digit:
//   0.07999996, 0.07999993, … mm for 0.08 mm pixels (ARCHITECTURE §6);
// - the scalar type and components are the frame's (8-bit grey for a B-scan), and the
//   timestamp is the frame's, in UTC seconds.
// The message returned holds what the receiver reads: that float spacing, those float unit
// directions and the first pixel's centre (the float centre less half the image); encoded again,
// its wire matrix is PlusServer's to within one float rounding.
//
// Returns nullopt unless `imageToReference` is a rotation (or a mirroring) times a positive
// pixel size per axis plus a translation; the caller reports or skips that.
std::optional<ImageMessage> MakePlusImageMessage(const std::string& deviceName,
                                                 const DeviceImage& image,
                                                 const Eigen::Matrix4d& imageToReference,
                                                 double timestamp_s);

}  // namespace emtrust
