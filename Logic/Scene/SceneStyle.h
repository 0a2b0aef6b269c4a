#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace emtrust {

// How a 3D view of the scene tells its items apart: colours and marker shapes, in one place for
// every host (the trust states' colours are OutlineStyleOf's, Vision/BScanOverlay.h). None is a
// state colour (green, red, yellow, grey), so that only the B-scan's outline speaks of trust.
struct SceneColour {
  std::uint8_t red = 0;
  std::uint8_t green = 0;
  std::uint8_t blue = 0;
};

enum class MarkerShape { kDisc, kSquare, kDiamond, kTriangle, kCross };

// A tip pose marked in the view, with its legend's words.
struct TipMarkerStyle {
  const char* node;   // the scene node (outputs:: or scene:: name)
  const char* label;  // the legend's text
  SceneColour colour;
  MarkerShape shape;
  // How much older than the measured tip its pose may be and still be shown beside it.
  double staleAfter_s;
};

// The measured tip, the two corrections, the fused tip (with a bending calibration) and the
// simulator's truth, in legend order.
inline constexpr std::size_t kTipMarkers = 5;
const std::array<TipMarkerStyle, kTipMarkers>& TipMarkerStyles();
// A marked pose older than the measured tip by more than this is gone, not beside it: the
// vision-based correction is published only for frames in which it found the tip.
inline constexpr double kMarkerStaleAfter_s = 0.5;
// The fused tip is published with the EM sample it fuses, and only where it can be trusted: a
// marker of an older sample's would show a correction the current sample does not have.
inline constexpr double kSameSample_s = 1e-6;
// Whether the marker of a pose of time `time_s` is shown beside the measured tip of `tip_s`.
bool MarkerShown(double time_s, double tip_s, double staleAfter_s = kMarkerStaleAfter_s);

namespace scene_colours {
inline constexpr SceneColour kShaft{150, 160, 178};  // rigid shaft, steel
inline constexpr SceneColour kBend{52, 56, 66};      // flexible section, rubber sleeve
inline constexpr SceneColour kTip{185, 192, 208};    // rigid tip with the array
inline constexpr SceneColour kLaparoscope{205, 200, 190};
inline constexpr SceneColour kFrustum{110, 170, 255};
inline constexpr SceneColour kFieldGenerator{214, 200, 170};
inline constexpr SceneColour kBackgroundTop{58, 66, 86};
inline constexpr SceneColour kBackgroundBottom{16, 18, 24};
inline constexpr SceneColour kText{235, 235, 235};
}  // namespace scene_colours

}  // namespace emtrust
