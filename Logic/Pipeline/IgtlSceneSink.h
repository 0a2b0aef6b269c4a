#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "IGTL/BufferPool.h"
#include "IGTL/MessageCodec.h"
#include "IGTL/Messages.h"
#include "Pipeline/SceneSink.h"

namespace emtrust {

// The numbers of one update, NaN where not known: δ and its parts (UNKNOWN samples), the tip's
// own distrust and the fused tip's 1-σ (without a bending calibration, or where no estimate of
// the tip fits the model).
struct TrustScalars {
  double distrust = std::numeric_limits<double>::quiet_NaN();
  double translation_mm = std::numeric_limits<double>::quiet_NaN();
  double rotation_deg = std::numeric_limits<double>::quiet_NaN();
  double tipDistrust_mm = std::numeric_limits<double>::quiet_NaN();
  double tipFusedSigma_mm = std::numeric_limits<double>::quiet_NaN();
};

// Status text of one update, as `emtrust run` sends it in STRING `EMTrustStatus` (contract):
// {"Timestamp": s, "State": "OK", "Distrust": x, "DistrustTranslation_mm": x,
//  "DistrustRotation_deg": x, "TipDistrust_mm": x, "TipFusedSigma_mm": x, "Reason": "…"}; a
// number that is not known is null.
std::string TrustStatusJson(double time_s, TrustState state, const TrustScalars& scalars,
                            std::string_view reason);

inline constexpr const char* kStatusDeviceName = "EMTrustStatus";

// The scene as OpenIGTLink messages: transforms as TRANSFORM, images as IMAGE, and each update's
// scalars and state as one STRING `EMTrustStatus`. `send` gets every message encoded (e.g. the
// server's Broadcast). Images are encoded straight from the pipeline's pixels into buffers that
// come back for the next frame once sent.
class IgtlSceneSink : public SceneSink {
 public:
  using Sender = std::function<void(std::shared_ptr<const Bytes>)>;
  explicit IgtlSceneSink(Sender send);

  void SetTransform(std::string_view name, const Rigid3& transform, double time_s) override;
  void SetScalar(std::string_view name, double value, double time_s) override;
  void SetState(TrustState state, std::string_view reason, double time_s) override;
  void SetImage(std::string_view name, const SceneImage& image) override;

 private:
  void Publish(const Message& message);

  Sender send_;
  std::shared_ptr<BufferPool> images_ = BufferPool::Create();
  ImageMessage imageFields_;  // the header fields of the image being sent; no pixels
  TrustScalars scalars_;
};

}  // namespace emtrust
