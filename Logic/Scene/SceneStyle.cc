#include "Scene/SceneStyle.h"

#include "Pipeline/OnlinePipeline.h"
#include "Scene/SceneModel.h"

namespace emtrust {

const std::array<TipMarkerStyle, kTipMarkers>& TipMarkerStyles() {
  static const std::array<TipMarkerStyle, kTipMarkers> styles = {{
      {outputs::kTipToTracker,
       "measured tip (EM)",
       {235, 60, 220},
       MarkerShape::kDisc,
       kMarkerStaleAfter_s},
      {outputs::kTipRedundToTracker,
       "corrected: redundancy",
       {0, 200, 255},
       MarkerShape::kSquare,
       kMarkerStaleAfter_s},
      {outputs::kTipVisionToTracker,
       "corrected: vision",
       {90, 110, 255},
       MarkerShape::kDiamond,
       kMarkerStaleAfter_s},
      {outputs::kTipFusedToTracker,
       "fused (bending model)",
       {255, 160, 200},
       MarkerShape::kTriangle,
       kSameSample_s},
      {scene::kTipTrueToTracker,
       "true tip (simulator)",
       {255, 255, 255},
       MarkerShape::kCross,
       kMarkerStaleAfter_s},
  }};
  return styles;
}

bool MarkerShown(double time_s, double tip_s, double staleAfter_s) {
  // NaN (no value yet) on either side compares false.
  return time_s >= tip_s - staleAfter_s;
}

}  // namespace emtrust
