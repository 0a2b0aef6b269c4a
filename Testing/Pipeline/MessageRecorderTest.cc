// The recorder behind `emtrust run --record`: every image of a stream whose spacing jitters as a
// real PlusServer's does stays in one file; a real change of geometry opens the next file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <set>

#include "IO/Sequence/SequenceReader.h"
#include "Pipeline/MessageRecorder.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;

class MessageRecorderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::path(::testing::TempDir()) / ("emtrust_recorder_" + std::to_string(getpid()));
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string File(const std::string& name) const { return (folder_ / name).string(); }

  fs::path folder_;
};

ImageMessage Frame(int index, double spacing_mm, int width = 82, int height = 62) {
  ImageMessage image;
  image.deviceName = "Image_Reference";
  image.timestamp_s = 1000.0 + 0.08 * index;
  image.width = width;
  image.height = height;
  image.spacing_mm = Eigen::Vector3d(spacing_mm, spacing_mm, spacing_mm);
  image.pixels.assign(std::size_t(width) * height, std::uint8_t(index));
  return image;
}

// The spacing a receiver reads from PlusServer for 0.08 mm pixels: the float norm of a float
// column of the image-to-reference matrix, which turns with the probe frame by frame.
double PlusServerSpacing(int index) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1.0, 2.0, 3.0 + 0.01 * index).normalized();
  const Eigen::Vector3d turned =
      Eigen::AngleAxisd(0.05 * index, axis) * Eigen::Vector3d(0.3, -0.8, 0.52).normalized();
  const Eigen::Vector3f column = (0.08 * turned).cast<float>();
  return std::sqrt(column.x() * column.x() + column.y() * column.y() + column.z() * column.z());
}

TEST_F(MessageRecorderTest, KeepsEveryFrameOfAStreamWhoseSpacingJittersInTheSeventhDigit) {
  MessageRecorder recorder(File("rec.igs.mha"));
  std::set<double> spacings;
  for (int k = 0; k < 55; ++k) {
    spacings.insert(PlusServerSpacing(k));
    recorder.Record(Frame(k, PlusServerSpacing(k)));
  }
  // As the PlusServer sent them: 0.07999996, 0.07999993, …
  recorder.Record(Frame(55, 0.07999996));
  recorder.Record(Frame(56, 0.07999993));
  recorder.Close();
  ASSERT_GT(spacings.size(), 1u) << "the test's stream jitters";
  EXPECT_EQ(recorder.recorded(), 57u);
  EXPECT_EQ(recorder.skipped(), 0u);
  EXPECT_TRUE(recorder.notes().empty());
  const Sequence images = ReadSequence(recorder.ImagePath("Image_Reference"));
  ASSERT_EQ(images.frameCount(), 57u);
  EXPECT_NEAR(images.geometry().spacing.x(), 0.08, 1e-6);
  EXPECT_EQ(images.FramePixels(56)[0], 56);
  EXPECT_FALSE(fs::exists(recorder.ImagePath("Image_Reference", 2)));
}

TEST_F(MessageRecorderTest, ARealChangeOfGeometryStartsTheNextFileAndSaysSo) {
  MessageRecorder recorder(File("rec.igs.mha"));
  for (int k = 0; k < 5; ++k) recorder.Record(Frame(k, 0.08));
  for (int k = 5; k < 8; ++k) recorder.Record(Frame(k, 0.1));           // deeper: larger pixels
  for (int k = 8; k < 10; ++k) recorder.Record(Frame(k, 0.1, 64, 48));  // another size
  recorder.Close();
  EXPECT_EQ(recorder.recorded(), 10u);
  EXPECT_EQ(recorder.ImagePath("Image_Reference", 2), File("rec_Image_Reference_2.igs.mha"));
  const Sequence first = ReadSequence(File("rec_Image_Reference.igs.mha"));
  const Sequence second = ReadSequence(File("rec_Image_Reference_2.igs.mha"));
  const Sequence third = ReadSequence(File("rec_Image_Reference_3.igs.mha"));
  EXPECT_EQ(first.frameCount(), 5u);
  EXPECT_EQ(second.frameCount(), 3u);
  EXPECT_EQ(third.frameCount(), 2u);
  EXPECT_DOUBLE_EQ(second.geometry().spacing.x(), 0.1);
  EXPECT_EQ(third.geometry().width, 64u);
  EXPECT_EQ(second.FramePixels(0)[0], 5);
  ASSERT_EQ(recorder.notes().size(), 2u);
  EXPECT_EQ(recorder.notes()[0],
            "Image_Reference: geometry changed (spacing 0.08 0.08 0.08 -> 0.1 0.1 0.1 mm) after 5 "
            "frames; recording it to " +
                File("rec_Image_Reference_2.igs.mha"));
  EXPECT_NE(recorder.notes()[1].find("size 82x62 -> 64x48"), std::string::npos)
      << recorder.notes()[1];
}

TEST_F(MessageRecorderTest, AnImageWhosePixelsDoNotFillItIsCountedAsSkipped) {
  MessageRecorder recorder(File("rec.igs.mha"));
  ImageMessage image = Frame(0, 0.08);
  image.pixels.pop_back();
  recorder.Record(image);
  recorder.Record(Frame(1, 0.08));
  recorder.Close();
  EXPECT_EQ(recorder.recorded(), 1u);
  EXPECT_EQ(recorder.skipped(), 1u);
}

}  // namespace
}  // namespace emtrust
