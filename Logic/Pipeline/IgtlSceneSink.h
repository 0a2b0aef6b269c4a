#pragma once

#include <functional>
#include <string>

#include "IGTL/Messages.h"
#include "Pipeline/SceneSink.h"

namespace emtrust {

// Status text of one update, as `emtrust run` sends it in STRING `EMTrustStatus` (contract):
// {"Timestamp": s, "State": "OK", "Distrust": x, "DistrustTranslation_mm": x,
//  "DistrustRotation_deg": x, "Reason": "…"}; a distrust that is not known (NaN) is null.
std::string TrustStatusJson(double time_s, TrustState state, double distrust, double translation_mm,
                            double rotation_deg, std::string_view reason);

inline constexpr const char* kStatusDeviceName = "EMTrustStatus";

// The scene as OpenIGTLink messages: transforms as TRANSFORM, images as IMAGE, and each update's
// scalars and state as one STRING `EMTrustStatus`. `send` gets every message (e.g. the server's
// Broadcast).
class IgtlSceneSink : public SceneSink {
 public:
  explicit IgtlSceneSink(std::function<void(const Message&)> send);

  void SetTransform(std::string_view name, const Rigid3& transform, double time_s) override;
  void SetScalar(std::string_view name, double value, double time_s) override;
  void SetState(TrustState state, std::string_view reason, double time_s) override;
  void SetImage(std::string_view name, const SceneImage& image) override;

 private:
  void ClearScalars();

  std::function<void(const Message&)> send_;
  double distrust_;
  double translation_mm_;
  double rotation_deg_;
};

}  // namespace emtrust
