#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>

namespace emtrust {

// Pixel element types a sequence's frames may hold (MetaIO MET_UCHAR..., NRRD uint8...).
enum class ElementType { kUInt8, kInt8, kUInt16, kInt16, kUInt32, kInt32, kFloat32, kFloat64 };

std::size_t ElementSize(ElementType type);

// Layout and placement shared by all frames of a recording. A tracker-only recording has
// width and height 0 (DimSize = 0 0 N) and no pixels.
struct ImageGeometry {
  std::size_t width = 0;
  std::size_t height = 0;
  std::size_t components = 1;  // 1 grey, 3 RGB
  ElementType elementType = ElementType::kUInt8;
  // Point of pixel (i, j) of frame k: origin + direction * spacing.asDiagonal() * (i, j, k).
  // MetaIO: ElementSpacing, Offset, TransformMatrix (its numbers 3c..3c+2 are column c here,
  // the direction of axis c); NRRD: space directions and space origin.
  Eigen::Vector3d spacing = Eigen::Vector3d::Ones();
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d direction = Eigen::Matrix3d::Identity();

  bool HasPixels() const { return width > 0 && height > 0; }
  // Bytes of one frame, 0 without pixels. The reader has checked that this does not overflow.
  std::size_t FrameBytes() const { return width * height * components * ElementSize(elementType); }
};

// Exact equality, number for number: what a file must read back as. Frames of one stream are
// compared with SameImageGeometry instead.
bool operator==(const ImageGeometry& a, const ImageGeometry& b);
inline bool operator!=(const ImageGeometry& a, const ImageGeometry& b) { return !(a == b); }

// How far the spacing and origin of one stream's frames may differ and still be one geometry.
// A real PlusServer derives each IMAGE's spacing from its single-precision matrix, frame by
// frame (ARCHITECTURE §6): 0.07999996, 0.07999993, … mm for a 0.08 mm pixel, a relative spread
// of about 1e-6; a scanner's change of depth or zoom changes the spacing by percents.
inline constexpr double kGeometryTolerance = 1e-5;

// Component by component |a − b| ≤ tolerance · max(|a|, |b|).
bool NearlyEqual(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                 double tolerance = kGeometryTolerance);

// Whether frames of geometry `b` belong with frames of geometry `a` in one stream — one file,
// one buffer — the comparison everything that holds a stream's geometry makes. The pixel layout
// must be equal (width, height, components, element type); the placement only within
// `tolerance`: the spacing by NearlyEqual, the origin within `tolerance` times the largest of
// both origins' lengths and the image's extent (so that an origin near zero is not held to the
// last bit), the directions (unit axes) within `tolerance`.
bool SameImageGeometry(const ImageGeometry& a, const ImageGeometry& b,
                       double tolerance = kGeometryTolerance);

// What differs from `from` to `to`, for a log line, e.g. "size 820x616 -> 640x480" or
// "spacing 0.08 0.08 1 -> 0.1 0.1 1 mm"; parts joined by ", ".
std::string DescribeGeometryChange(const ImageGeometry& from, const ImageGeometry& to,
                                   double tolerance = kGeometryTolerance);

}  // namespace emtrust
