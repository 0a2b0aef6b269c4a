#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "Core/Geometry/TransformName.h"

namespace emtrust {

// How to compute a wanted transform from the ones a recording holds, as PlusServer's transform
// repository does: the transform itself, its inverse, or a product of two through a common
// frame, e.g. ProbeToReference = ReferenceToTracker⁻¹ · ProbeToTracker.
struct TransformStep {
  std::string name;  // as stored, e.g. "ReferenceToTracker"
  bool inverted = false;
};

struct TransformPath {
  TransformName target;
  std::vector<TransformStep> steps;  // applied right to left: product = steps[0] · steps[1] ...

  // "ProbeToReference = inverse(ReferenceToTracker) * ProbeToTracker"
  std::string Describe() const;
};

// The shortest way to get `target` from `available` (stored transform names): direct, then
// inverse, then one composition through a common frame. Throws InputError naming the target and
// the available transforms when there is none, or when two compositions through different
// frames would both fit (an ambiguity the caller must resolve by naming a stored transform).
TransformPath FindTransformPath(const std::string& target,
                                const std::vector<std::string>& available);

// The stored matrix of `name` in one frame, or nullptr when the frame lacks it or it is invalid.
using TransformLookup = std::function<const Eigen::Matrix4d*(const std::string& name)>;

// The path's product for one frame; nullopt when a transform it needs is missing there.
std::optional<Eigen::Matrix4d> Evaluate(const TransformPath& path, const TransformLookup& lookup);

}  // namespace emtrust
