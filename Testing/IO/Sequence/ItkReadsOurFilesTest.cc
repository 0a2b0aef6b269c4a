// What we write must open in the readers PLUS users have. 3D Slicer reads images through ITK, so
// ITK's own MetaIO and NRRD readers (the real ones, from Debian's ITK) must read our files with
// the same frames, pixels and per-frame fields. ITK is used here only: see the sequence-file
// README for why our reader is not ITK's.
#include <gtest/gtest.h>
#include <itkImage.h>
#include <itkImageFileReader.h>
#include <itkMetaDataObject.h>
#include <itkMetaImageIO.h>
#include <itkNrrdImageIO.h>
#include <itkVectorImage.h>

#include <cstring>
#include <string>

#include "Core/Geometry/MatrixText.h"
#include "IO/Sequence/SequenceWriter.h"
#include "SequenceTestSupport.h"

namespace emtrust {
namespace {

using testing::GreyGeometry;
using testing::MakeTestSequence;
using testing::TemporaryFolder;

constexpr std::size_t kWidth = 16, kHeight = 12, kFrames = 4;

std::string Field(const itk::MetaDataDictionary& dictionary, const std::string& key) {
  std::string value;
  itk::ExposeMetaData<std::string>(dictionary, key, value);
  return value;
}

void ExpectMetaImageReadsBack(bool compress) {
  TemporaryFolder folder;
  const Sequence written = MakeTestSequence(GreyGeometry(kWidth, kHeight), kFrames, 91);
  const std::string path = folder.Path("written.igs.mha");
  WriteSequence(path, written, SequenceWriteOptions{compress});

  using Image = itk::Image<unsigned char, 3>;
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetImageIO(itk::MetaImageIO::New());
  reader->SetFileName(path);
  ASSERT_NO_THROW(reader->Update());
  const Image::SizeType size = reader->GetOutput()->GetLargestPossibleRegion().GetSize();
  EXPECT_EQ(size[0], kWidth);
  EXPECT_EQ(size[1], kHeight);
  EXPECT_EQ(size[2], kFrames);
  EXPECT_EQ(std::memcmp(reader->GetOutput()->GetBufferPointer(), written.pixels().data(),
                        written.pixels().size()),
            0);

  const itk::MetaDataDictionary& dictionary = reader->GetImageIO()->GetMetaDataDictionary();
  const SequenceFrame& frame = written.frame(2);
  double timestamp_s = 0.0;
  ASSERT_TRUE(ParseNumber(Field(dictionary, "Seq_Frame0002_Timestamp"), &timestamp_s));
  EXPECT_EQ(timestamp_s, frame.timestamp_s);
  const SequenceTransform& transform = frame.transforms.front();
  Eigen::Matrix4d matrix;
  ASSERT_TRUE(
      ParseMatrix16(Field(dictionary, "Seq_Frame0002_" + transform.name + "Transform"), &matrix));
  EXPECT_EQ(matrix, transform.matrix);
  EXPECT_EQ(Field(dictionary, "Seq_Frame0002_" + transform.name + "TransformStatus"),
            std::string(ToString(transform.status)));
}

TEST(ItkReadsOurFilesTest, MetaImageSequence) { ExpectMetaImageReadsBack(false); }

TEST(ItkReadsOurFilesTest, CompressedMetaImageSequence) { ExpectMetaImageReadsBack(true); }

TEST(ItkReadsOurFilesTest, NrrdSequence) {
  TemporaryFolder folder;
  const Sequence written = MakeTestSequence(GreyGeometry(kWidth, kHeight), kFrames, 92);
  const std::string path = folder.Path("written.igs.nrrd");
  WriteSequence(path, written);

  // PLUS's NRRD sequences say `kinds: domain domain list`; ITK reads the list axis as the
  // components of a 2D vector image (Slicer's sequence reader takes it as the frame axis).
  using Image = itk::VectorImage<unsigned char, 2>;
  auto reader = itk::ImageFileReader<Image>::New();
  reader->SetImageIO(itk::NrrdImageIO::New());
  reader->SetFileName(path);
  ASSERT_NO_THROW(reader->Update());
  const Image* image = reader->GetOutput();
  ASSERT_EQ(image->GetNumberOfComponentsPerPixel(), kFrames);
  const Image::SizeType size = image->GetLargestPossibleRegion().GetSize();
  ASSERT_EQ(size[0], kWidth);
  ASSERT_EQ(size[1], kHeight);
  for (std::size_t k = 0; k < kFrames; ++k) {
    const std::uint8_t* frame = written.FramePixels(k);
    for (std::size_t i = 0; i < kWidth * kHeight; ++i) {
      ASSERT_EQ(image->GetBufferPointer()[i * kFrames + k], frame[i]) << "frame " << k;
    }
  }
  double timestamp_s = 0.0;
  ASSERT_TRUE(
      ParseNumber(Field(reader->GetImageIO()->GetMetaDataDictionary(), "Seq_Frame0001_Timestamp"),
                  &timestamp_s));
  EXPECT_EQ(timestamp_s, written.frame(1).timestamp_s);
}

}  // namespace
}  // namespace emtrust
