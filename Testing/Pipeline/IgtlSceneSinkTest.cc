// The scene as the bridge sends it: what IgtlSceneSink hands its sender decodes to the contract's
// messages, and image buffers come back for the next frame.
#include <gtest/gtest.h>

#include <vector>

#include "Pipeline/IgtlSceneSink.h"
#include "Pipeline/OnlinePipeline.h"

namespace emtrust {
namespace {

struct Sent {
  std::vector<std::shared_ptr<const Bytes>> messages;
  IgtlSceneSink sink{[this](std::shared_ptr<const Bytes> m) { messages.push_back(std::move(m)); }};
  template <class T>
  T Decoded(std::size_t index) const {
    const DecodeResult result = Decode(*messages.at(index));
    EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().Describe());
    return result.ok() ? std::get<T>(result.message()) : T{};
  }
};

TEST(IgtlSceneSink, AnUpdateIsItsTransformsThenOneStatusString) {
  Sent sent;
  const Rigid3 tip = MakeRigid(Eigen::Quaterniond(0.9, 0.1, 0.2, -0.3).normalized(),
                               Eigen::Vector3d(1.0, -2.0, 250.0));
  sent.sink.SetTransform(outputs::kTipRedundToTracker, tip, 12.5);
  sent.sink.SetScalar(outputs::kDistrust, 6.25, 12.5);
  sent.sink.SetScalar(outputs::kDistrustTranslation, 2.5, 12.5);
  sent.sink.SetScalar(outputs::kDistrustRotation, 0.75, 12.5);
  sent.sink.SetState(TrustState::kDistorted, "", 12.5);
  sent.sink.SetState(TrustState::kUnknown, "ShaftBodyToTracker \"hidden\"", 12.6);
  ASSERT_EQ(sent.messages.size(), 3u);
  const auto transform = sent.Decoded<TransformMessage>(0);
  EXPECT_EQ(transform.deviceName, "TipRedundToTracker");
  EXPECT_LT((transform.transform.matrix() - tip.matrix()).norm(), 1e-4);
  EXPECT_EQ(sent.Decoded<StringMessage>(1).text,
            "{\"Timestamp\": 12.500000, \"State\": \"DISTORTED\", \"Distrust\": 6.25, "
            "\"DistrustTranslation_mm\": 2.5, \"DistrustRotation_deg\": 0.75, "
            "\"TipDistrust_mm\": null, \"TipFusedSigma_mm\": null, \"Reason\": \"\"}");
  // The scalars belong to one update: the next status without them has none.
  EXPECT_EQ(sent.Decoded<StringMessage>(2).text,
            "{\"Timestamp\": 12.600000, \"State\": \"UNKNOWN\", \"Distrust\": null, "
            "\"DistrustTranslation_mm\": null, \"DistrustRotation_deg\": null, "
            "\"TipDistrust_mm\": null, \"TipFusedSigma_mm\": null, "
            "\"Reason\": \"ShaftBodyToTracker \\\"hidden\\\"\"}");
  // With a bending calibration the update carries the tip's distrust too.
  sent.sink.SetScalar(outputs::kTipDistrust, 3.5, 12.7);
  sent.sink.SetState(TrustState::kCorrected, "", 12.7);
  EXPECT_NE(sent.Decoded<StringMessage>(3).text.find("\"TipDistrust_mm\": 3.5,"),
            std::string::npos);
}

TEST(IgtlSceneSink, ImagesGoOutWithTheirPoseAndTheirBuffersComeBack) {
  Sent sent;
  std::vector<std::uint8_t> pixels(64 * 48 * 3);
  for (std::size_t i = 0; i < pixels.size(); ++i) pixels[i] = std::uint8_t(i * 13);
  SceneImage image;
  image.time_s = 3.25;
  image.format = PixelFormat::kRgb8;
  image.width = 64;
  image.height = 48;
  image.imageToTracker.translation() = Eigen::Vector3d(5.0, 6.0, 7.0);
  image.pixels = pixels.data();
  sent.sink.SetImage(outputs::kOverlay, image);
  const auto overlay = sent.Decoded<ImageMessage>(0);
  EXPECT_EQ(overlay.deviceName, "Overlay");
  EXPECT_EQ(overlay.pixels, pixels);
  EXPECT_LT((overlay.imageToReference.translation() - Eigen::Vector3d(5, 6, 7)).norm(), 1e-4);
  const std::uint8_t* first = sent.messages[0]->data();
  sent.messages.clear();  // every client has sent it
  sent.sink.SetImage(outputs::kOverlay, image);
  EXPECT_EQ(sent.messages[0]->data(), first) << "the next frame is encoded into the same buffer";
}

}  // namespace
}  // namespace emtrust
