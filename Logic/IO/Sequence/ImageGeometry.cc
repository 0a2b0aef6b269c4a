#include "IO/Sequence/ImageGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace emtrust {

namespace {

std::string Numbers(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof text, "%.9g %.9g %.9g", v.x(), v.y(), v.z());
  return text;
}

std::string Size(const ImageGeometry& g) {
  return std::to_string(g.width) + "x" + std::to_string(g.height);
}

std::string Layout(const ImageGeometry& g) {
  return std::to_string(g.components) + " x " + std::to_string(ElementSize(g.elementType)) +
         " byte(s)";
}

// The image's diagonal, mm: the scale its origin is compared at.
double Extent_mm(const ImageGeometry& g) {
  return g.spacing.cwiseAbs()
      .cwiseProduct(Eigen::Vector3d(double(g.width), double(g.height), 1.0))
      .norm();
}

bool SameLayout(const ImageGeometry& a, const ImageGeometry& b) {
  return a.width == b.width && a.height == b.height && a.components == b.components &&
         a.elementType == b.elementType;
}

bool SameOrigin(const ImageGeometry& a, const ImageGeometry& b, double tolerance) {
  const double scale = std::max({a.origin.norm(), b.origin.norm(), Extent_mm(a), Extent_mm(b)});
  return (a.origin - b.origin).norm() <= tolerance * scale;
}

bool SameDirection(const ImageGeometry& a, const ImageGeometry& b, double tolerance) {
  return (a.direction - b.direction).cwiseAbs().maxCoeff() <= tolerance;
}

}  // namespace

std::size_t ElementSize(ElementType type) {
  switch (type) {
    case ElementType::kUInt8:
    case ElementType::kInt8:
      return 1;
    case ElementType::kUInt16:
    case ElementType::kInt16:
      return 2;
    case ElementType::kUInt32:
    case ElementType::kInt32:
    case ElementType::kFloat32:
      return 4;
    case ElementType::kFloat64:
      return 8;
  }
  return 1;
}

bool operator==(const ImageGeometry& a, const ImageGeometry& b) {
  return SameLayout(a, b) && a.spacing == b.spacing && a.origin == b.origin &&
         a.direction == b.direction;
}

bool NearlyEqual(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tolerance) {
  for (int i = 0; i < 3; ++i) {
    if (!(std::abs(a(i) - b(i)) <= tolerance * std::max(std::abs(a(i)), std::abs(b(i))))) {
      return false;
    }
  }
  return true;
}

bool SameImageGeometry(const ImageGeometry& a, const ImageGeometry& b, double tolerance) {
  return SameLayout(a, b) && NearlyEqual(a.spacing, b.spacing, tolerance) &&
         SameOrigin(a, b, tolerance) && SameDirection(a, b, tolerance);
}

std::string DescribeGeometryChange(const ImageGeometry& from, const ImageGeometry& to,
                                   double tolerance) {
  std::string parts;
  const auto add = [&parts](const std::string& part) {
    parts += (parts.empty() ? "" : ", ") + part;
  };
  if (from.width != to.width || from.height != to.height)
    add("size " + Size(from) + " -> " + Size(to));
  if (from.components != to.components || from.elementType != to.elementType) {
    add("pixels " + Layout(from) + " -> " + Layout(to));
  }
  if (!NearlyEqual(from.spacing, to.spacing, tolerance)) {
    add("spacing " + Numbers(from.spacing) + " -> " + Numbers(to.spacing) + " mm");
  }
  if (!SameOrigin(from, to, tolerance)) {
    add("origin " + Numbers(from.origin) + " -> " + Numbers(to.origin) + " mm");
  }
  if (!SameDirection(from, to, tolerance)) add("directions");
  return parts.empty() ? "no change" : parts;
}

}  // namespace emtrust
