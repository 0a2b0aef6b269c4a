#include "Scene/SceneNode.h"

namespace emtrust {

const char* ToString(NodeKind kind) {
  switch (kind) {
    case NodeKind::kFrame:
      return "frame";
    case NodeKind::kTransform:
      return "transform";
    case NodeKind::kImage:
      return "image";
    case NodeKind::kScalar:
      return "scalar";
    case NodeKind::kStatus:
      return "status";
  }
  return "frame";
}

const char* ToString(NodeOrigin origin) {
  switch (origin) {
    case NodeOrigin::kOutput:
      return "output";
    case NodeOrigin::kUpstream:
      return "upstream";
    case NodeOrigin::kCalibration:
      return "calibration";
    case NodeOrigin::kTruth:
      return "truth";
  }
  return "output";
}

}  // namespace emtrust
