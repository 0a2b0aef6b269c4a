// Transform resolution through measured transforms and CoordinateDefinitions, against
// matrices multiplied out by hand.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "Core/Geometry/InputError.h"
#include "DeviceTestData.h"
#include "IGTL/Devices/TransformResolver.h"

namespace emtrust {
namespace {

using testing::ImageToProbe;
using testing::ProbeToTracker;
using testing::ReferenceToTracker;
using testing::StylusToTracker;

DeviceSample Measured(TransformStatus referenceStatus = TransformStatus::kOk) {
  DeviceSample sample;
  sample.transforms = {{"ProbeToTracker", ProbeToTracker(), TransformStatus::kOk},
                       {"ReferenceToTracker", ReferenceToTracker(), referenceStatus},
                       {"StylusToTracker", StylusToTracker(), TransformStatus::kOk}};
  return sample;
}

const std::vector<std::string> kMeasured = {"ProbeToTracker", "ReferenceToTracker",
                                            "StylusToTracker"};

std::vector<CoordinateDefinition> Calibrations() {
  CoordinateDefinition image;
  image.from = "Image";
  image.to = "Probe";
  image.matrix = ImageToProbe();
  return {image};
}

ChainValue Value(const std::string& target, const DeviceSample& sample = Measured()) {
  const TransformResolver resolver(kMeasured, Calibrations());
  const std::optional<ChainValue> value =
      Evaluate(resolver.Resolve(TransformName::Parse(target), "test"), sample);
  EXPECT_TRUE(value.has_value());
  return value.value_or(ChainValue{});
}

void ExpectMatrixNear(const Eigen::Matrix4d& actual, const Eigen::Matrix4d& expected) {
  EXPECT_LT((actual - expected).cwiseAbs().maxCoeff(), 1e-9) << actual << "\nvs\n" << expected;
}

TEST(TransformResolver, DirectAndInverseMeasuredTransforms) {
  ExpectMatrixNear(Value("ProbeToTracker").matrix, ProbeToTracker());
  ExpectMatrixNear(Value("TrackerToReference").matrix, ReferenceToTracker().inverse());
}

TEST(TransformResolver, ProbeToReferenceThroughTheTracker) {
  // By hand: ReferenceToTracker⁻¹ = [Rx(90°)ᵀ | −Rx(90°)ᵀ·(−5, 40, 7)] = [Rx(90°)ᵀ | (5, −7, 40)];
  // Rx(90°)ᵀ·Rz(90°) has rows (0 −1 0), (0 0 1), (−1 0 0); Rx(90°)ᵀ·(10, 20, 30) = (10, 30, −20).
  Eigen::Matrix4d expected;
  expected << 0, -1, 0, 15,  //
      0, 0, 1, 23,           //
      -1, 0, 0, 20,          //
      0, 0, 0, 1;
  ExpectMatrixNear(Value("ProbeToReference").matrix, expected);
  ExpectMatrixNear(Value("ProbeToReference").matrix,
                   ReferenceToTracker().inverse() * ProbeToTracker());
}

TEST(TransformResolver, ImageToReferenceThroughACalibrationAndTwoPoses) {
  const Eigen::Matrix4d expected =
      ReferenceToTracker().inverse() * ProbeToTracker() * ImageToProbe();
  ExpectMatrixNear(Value("ImageToReference").matrix, expected);
  ExpectMatrixNear(Value("ReferenceToImage").matrix, expected.inverse());
  // The pixel size survives the chain: every column of the rotation block is 0.5 mm long.
  const Eigen::Vector3d norms =
      Value("ImageToReference").matrix.topLeftCorner<3, 3>().colwise().norm();
  EXPECT_LT((norms - Eigen::Vector3d::Constant(testing::kPixelSize_mm)).norm(), 1e-12);
}

TEST(TransformResolver, AFrameToItselfIsTheIdentity) {
  // How the device sets in PlusConfig/ send images in their own pixel frame ("Image_Image").
  EXPECT_TRUE(Value("ImageToImage").matrix.isIdentity());
}

TEST(TransformResolver, AnInvalidPoseOnTheChainMakesTheResultInvalid) {
  const DeviceSample sample = Measured(TransformStatus::kOutOfView);
  EXPECT_FALSE(Value("ProbeToReference", sample).valid);
  EXPECT_TRUE(Value("ProbeToTracker", sample).valid);
  // The switch states are valid poses in PLUS.
  EXPECT_TRUE(Value("ProbeToReference", Measured(TransformStatus::kSwitch1On)).valid);
}

TEST(TransformResolver, ASampleWithoutANeededPoseGivesNothing) {
  const TransformResolver resolver(kMeasured, Calibrations());
  const TransformChain chain = resolver.Resolve(TransformName::Parse("ProbeToReference"), "test");
  DeviceSample sample = Measured();
  sample.transforms.erase(sample.transforms.begin() + 1);
  EXPECT_FALSE(Evaluate(chain, sample).has_value());
}

TEST(TransformResolver, DescribesTheChainAsAProduct) {
  const TransformResolver resolver(kMeasured, Calibrations());
  EXPECT_EQ(resolver.Resolve(TransformName::Parse("ImageToReference"), "test").Describe(),
            "ImageToReference = inverse(ReferenceToTracker) * ProbeToTracker * ImageToProbe");
}

TEST(TransformResolver, AMeasuredTransformWinsOverAnEquallyShortCalibration) {
  CoordinateDefinition stale;
  stale.from = "Probe";
  stale.to = "Tracker";
  const TransformResolver resolver(kMeasured, {stale});
  const TransformChain chain = resolver.Resolve(TransformName::Parse("ProbeToTracker"), "test");
  ASSERT_EQ(chain.hops.size(), 1u);
  EXPECT_TRUE(chain.hops[0].measured);
}

TEST(TransformResolver, NoPathNamesTheTargetAndWhatIsAvailable) {
  const TransformResolver resolver(kMeasured, Calibrations());
  try {
    resolver.Resolve(TransformName::Parse("NeedleToReference"), "set.xml: TransformNames");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    const std::string text = error.what();
    EXPECT_NE(text.find("set.xml: TransformNames"), std::string::npos) << text;
    EXPECT_NE(text.find("NeedleToReference"), std::string::npos) << text;
    EXPECT_NE(text.find("ProbeToTracker, ReferenceToTracker, StylusToTracker"), std::string::npos)
        << text;
    EXPECT_NE(text.find("ImageToProbe"), std::string::npos) << text;
  }
}

CoordinateDefinition Definition(const std::string& from, const std::string& to) {
  CoordinateDefinition d;
  d.from = from;
  d.to = to;
  return d;
}

std::string LoopError(const std::vector<CoordinateDefinition>& updated) {
  try {
    RequireNoNewLoop(kMeasured, Calibrations(), updated);
  } catch (const InputError& error) {
    return error.what();
  }
  return "";
}

TEST(TransformResolver, UpdatesMayChangeDefinitionsAndJoinNewFramesButNotMakeLoops) {
  std::vector<CoordinateDefinition> changed = Calibrations();
  changed[0].matrix(0, 3) += 1.0;
  EXPECT_EQ(LoopError(changed), "");
  // Either direction of an existing definition is that definition.
  EXPECT_EQ(LoopError({Definition("Probe", "Image")}), "");
  std::vector<CoordinateDefinition> joined = Calibrations();
  joined.push_back(Definition("StylusTip", "Stylus"));
  EXPECT_EQ(LoopError(joined), "");

  std::vector<CoordinateDefinition> computed = Calibrations();
  computed.push_back(Definition("Probe", "Reference"));
  EXPECT_EQ(LoopError(computed),
            "UpdateTransform: ProbeToReference: expected a CoordinateDefinition or a transform "
            "between frames not yet joined, got a transform already computed as "
            "ProbeToReference = inverse(ReferenceToTracker) * ProbeToTracker");
  std::vector<CoordinateDefinition> throughImage = Calibrations();
  throughImage.push_back(Definition("Image", "Tracker"));
  EXPECT_NE(LoopError(throughImage).find("ImageToTracker = ProbeToTracker * ImageToProbe"),
            std::string::npos)
      << LoopError(throughImage);
}

}  // namespace
}  // namespace emtrust
