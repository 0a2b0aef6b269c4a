// OnlineSession's guided hand-eye capture: a transform tap that hands the three hand-eye streams
// to the capture, which ignores every other name itself. It takes the session's one tap, so a
// capture and another tap do not run together.
#include "Host/OnlineSession.h"
#include "Pipeline/HandEyeCapture.h"

namespace emtrust {

void OnlineSession::SetHandEyeCapture(std::shared_ptr<HandEyeCapture> capture) {
  if (!capture) {
    SetTransformTap(nullptr);
    return;
  }
  SetTransformTap(std::make_shared<const TransformTap>(
      [capture = std::move(capture)](const TransformMessage& message) {
        capture->OnTransform(message);
      }));
}

}  // namespace emtrust
