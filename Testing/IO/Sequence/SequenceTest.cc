#include <gtest/gtest.h>

#include <stdexcept>

#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceFormat.h"

namespace emtrust {
namespace {

ImageGeometry Rgb(std::size_t width, std::size_t height) {
  ImageGeometry geometry;
  geometry.width = width;
  geometry.height = height;
  geometry.components = 3;
  return geometry;
}

TEST(SequenceTest, FramesShareOneContiguousPixelBuffer) {
  Sequence sequence(Rgb(4, 2));
  ASSERT_EQ(sequence.geometry().FrameBytes(), 24u);
  std::vector<std::uint8_t> pixels(24);
  for (std::uint8_t frame = 0; frame < 3; ++frame) {
    for (std::size_t i = 0; i < pixels.size(); ++i)
      pixels[i] = static_cast<std::uint8_t>(frame * 100 + i);
    sequence.AddFrame({}, pixels.data());
  }
  ASSERT_EQ(sequence.pixels().size(), 72u);
  for (std::size_t frame = 0; frame < 3; ++frame) {
    EXPECT_EQ(sequence.FramePixels(frame), sequence.pixels().data() + 24 * frame);
    EXPECT_EQ(sequence.FramePixels(frame)[5], frame * 100 + 5);
  }
  EXPECT_THROW(sequence.FramePixels(3), std::out_of_range);
}

TEST(SequenceTest, FrameWithoutPixelsIsBlankAndTrackerOnlyHasNone) {
  Sequence image(Rgb(2, 2));
  image.AddFrame({});
  EXPECT_EQ(image.pixels(), std::vector<std::uint8_t>(12, 0));
  Sequence trackerOnly;
  trackerOnly.AddFrame({});
  trackerOnly.AddFrame({});
  EXPECT_FALSE(trackerOnly.geometry().HasPixels());
  EXPECT_EQ(trackerOnly.frameCount(), 2u);
  EXPECT_TRUE(trackerOnly.pixels().empty());
}

TEST(SequenceTest, ElementSizeCountsInFrameBytes) {
  ImageGeometry geometry = Rgb(5, 3);
  geometry.elementType = ElementType::kUInt16;
  EXPECT_EQ(geometry.FrameBytes(), 5u * 3 * 3 * 2);
  EXPECT_EQ(ElementSize(ElementType::kFloat64), 8u);
  EXPECT_EQ(ElementSize(ElementType::kInt8), 1u);
}

TEST(SequenceTest, FindsTransformsAndFieldsByName) {
  SequenceFrame frame;
  frame.transforms.push_back({"ProbeToTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
  frame.transforms.push_back(
      {"StylusToTracker", Eigen::Matrix4d::Zero(), TransformStatus::kInvalid});
  frame.fields.push_back({"Comment", "hello"});
  ASSERT_NE(FindTransform(frame, "StylusToTracker"), nullptr);
  EXPECT_EQ(FindTransform(frame, "StylusToTracker")->status, TransformStatus::kInvalid);
  EXPECT_EQ(FindTransform(frame, "Stylus"), nullptr);
  FindTransform(frame, "ProbeToTracker")->status = TransformStatus::kMissing;
  EXPECT_EQ(frame.transforms[0].status, TransformStatus::kMissing);
  ASSERT_NE(FindField(frame.fields, "Comment"), nullptr);
  EXPECT_EQ(*FindField(frame.fields, "Comment"), "hello");
  EXPECT_EQ(FindField(frame.fields, "comment"), nullptr);
}

TEST(SequenceTest, TransformNamesInOrderOfFirstAppearance) {
  Sequence sequence;
  SequenceFrame first;
  first.transforms.push_back({"ProbeToTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
  SequenceFrame second;
  second.transforms.push_back(
      {"StylusToTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
  second.transforms.push_back(
      {"ProbeToTracker", Eigen::Matrix4d::Identity(), TransformStatus::kOk});
  sequence.AddFrame(first);
  sequence.AddFrame(second);
  EXPECT_EQ(sequence.TransformNames(),
            (std::vector<std::string>{"ProbeToTracker", "StylusToTracker"}));
}

TEST(SequenceTest, AssemblingRefusesAPixelBufferOfTheWrongSize) {
  std::vector<SequenceFrame> frames(2);
  EXPECT_THROW(Sequence(Rgb(2, 2), {}, frames, std::vector<std::uint8_t>(23)),
               std::invalid_argument);
  EXPECT_NO_THROW(Sequence(Rgb(2, 2), {}, frames, std::vector<std::uint8_t>(24)));
}

TEST(CompanionPath, PutsTheSuffixBeforeTheExtension) {
  EXPECT_EQ(CompanionPath("a/rec.igs.mha", "Ultrasound"), "a/rec_Ultrasound.igs.mha");
  EXPECT_EQ(CompanionPath("rec.igs.nrrd", "Laparoscope"), "rec_Laparoscope.igs.mha");
  EXPECT_EQ(CompanionPath("rec.mha", "Ultrasound"), "rec_Ultrasound.igs.mha");
  EXPECT_EQ(CompanionPath("rec", "Laparoscope"), "rec_Laparoscope.igs.mha");
}

}  // namespace
}  // namespace emtrust
