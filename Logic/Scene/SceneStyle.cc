#include "Scene/SceneStyle.h"

#include "Pipeline/OnlinePipeline.h"
#include "Scene/SceneModel.h"

namespace emtrust {

const std::array<TipMarkerStyle, kTipMarkers>& TipMarkerStyles() {
  static const std::array<TipMarkerStyle, kTipMarkers> styles = {{
      {outputs::kTipToTracker, "measured tip (EM)", {235, 60, 220}, MarkerShape::kDisc},
      {outputs::kTipRedundToTracker, "corrected: redundancy", {0, 200, 255}, MarkerShape::kSquare},
      {outputs::kTipVisionToTracker, "corrected: vision", {90, 110, 255}, MarkerShape::kDiamond},
      {outputs::kTipFusedToTracker,
       "fused (bending model)",
       {255, 160, 200},
       MarkerShape::kTriangle},
      {scene::kTipTrueToTracker, "true tip (simulator)", {255, 255, 255}, MarkerShape::kCross},
  }};
  return styles;
}

bool MarkerShown(double time_s, double tip_s) {
  // NaN (no value yet) on either side compares false.
  return time_s >= tip_s - kMarkerStaleAfter_s;
}

}  // namespace emtrust
