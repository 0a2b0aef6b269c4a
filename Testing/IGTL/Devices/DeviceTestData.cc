#include "DeviceTestData.h"

#include <Eigen/Geometry>
#include <sstream>

namespace emtrust::testing {
namespace {

Eigen::Matrix4d Pose(const Eigen::AngleAxisd& rotation, const Eigen::Vector3d& translation_mm) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotation.toRotationMatrix();
  m.topRightCorner<3, 1>() = translation_mm;
  return m;
}

std::string MatrixText(const Eigen::Matrix4d& m) {
  std::ostringstream text;
  text.precision(17);
  for (int i = 0; i < 16; ++i) text << (i ? " " : "") << m(i / 4, i % 4);
  return text.str();
}

}  // namespace

Eigen::Matrix4d ProbeToTracker() {
  return Pose(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()), {10, 20, 30});
}

Eigen::Matrix4d ReferenceToTracker() {
  return Pose(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()), {-5, 40, 7});
}

Eigen::Matrix4d StylusToTracker() {
  return Pose(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 1, 0).normalized()), {1, 2, 3});
}

Eigen::Matrix4d ImageToProbe() {
  Eigen::Matrix4d m = Pose(Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitZ()), {3, -2, 1});
  m.topLeftCorner<3, 3>() *= kPixelSize_mm;
  return m;
}

Sequence SmallRecording(int frames) {
  ImageGeometry geometry;
  geometry.width = kImageWidth;
  geometry.height = kImageHeight;
  Sequence sequence(geometry);
  for (int k = 0; k < frames; ++k) {
    SequenceFrame frame;
    frame.timestamp_s = kFirstTimestamp_s + k * kFrameInterval_s;
    frame.transforms.push_back({"ProbeToTracker", ProbeToTracker(), TransformStatus::kOk});
    frame.transforms.push_back({"ReferenceToTracker", ReferenceToTracker(), TransformStatus::kOk});
    frame.transforms.push_back({"StylusToTracker", StylusToTracker(),
                                k % 2 == 0 ? TransformStatus::kOk : TransformStatus::kOutOfView});
    frame.imageStatus = ImageStatus::kOk;
    const std::vector<std::uint8_t> pixels(kImageWidth * kImageHeight, std::uint8_t(k));
    sequence.AddFrame(frame, pixels.data());
  }
  return sequence;
}

std::string SmallDeviceSet(const std::string& sequenceFile, bool sendValidTransformsOnly) {
  return R"(<PlusConfiguration version="2.1">
  <DataCollection StartupDelaySec="1.0">
    <Device Id="TrackedVideoDevice" Type="SavedDataSource" SequenceFile=")" +
         sequenceFile +
         R"(" UseData="IMAGE_AND_TRANSFORM" UseOriginalTimestamps="TRUE" RepeatEnabled="FALSE"/>
  </DataCollection>
  <PlusOpenIGTLinkServer ListeningPort="18999" SendValidTransformsOnly=")" +
         (sendValidTransformsOnly ? "true" : "false") + R"(" OutputChannelId="TrackedVideoStream">
    <DefaultClientInfo>
      <MessageTypes><Message Type="IMAGE"/><Message Type="TRANSFORM"/></MessageTypes>
      <TransformNames>
        <Transform Name="ProbeToTracker"/>
        <Transform Name="ProbeToReference"/>
        <Transform Name="StylusToTracker"/>
      </TransformNames>
      <ImageNames><Image Name="Image" EmbeddedTransformToFrame="Reference"/></ImageNames>
    </DefaultClientInfo>
  </PlusOpenIGTLinkServer>
  <CoordinateDefinitions>
    <Transform From="Image" To="Probe" Matrix=")" +
         MatrixText(ImageToProbe()) + R"("/>
  </CoordinateDefinitions>
</PlusConfiguration>
)";
}

}  // namespace emtrust::testing
