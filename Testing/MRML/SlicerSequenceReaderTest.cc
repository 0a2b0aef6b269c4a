// What EMTrust writes, loaded by Slicer's own sequence reader (Slicer v5.2.2's
// vtkMRMLLinearTransformSequenceStorageNode::ReadSequenceFileTransforms, from ../shared/slicer),
// as it loads PLUS's own files: every transform a sequence node holding each frame that has it,
// the matrices and timestamps those of EMTrust's ReadSequence of the same file. Files from the
// real `emtrust simulate` and `emtrust detect`, from MessageRecorder (`run --record`), and PLUS's
// recordings before and after EMTrust re-wrote them.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "Cli/CommandRun.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceWriter.h"
#include "MRML/SlicerSequenceReader.h"
#include "Pipeline/MessageRecorder.h"
#include "Support/PlusData.h"

namespace emtrust {
namespace {

namespace fs = std::filesystem;
using testing::ReadWithSlicer;
using testing::RunEmtrust;
using testing::SlicerLoadedSequences;

// Both readers parse the same printed digits with a correctly rounded conversion.
constexpr double kMatrixTolerance = 1e-9;
// Slicer prints each frame's timestamp with 3 decimals as the item's index value.
constexpr double kIndexTolerance_s = 0.0005 + 1e-9;

// One transform's frames, as a file or a recorder holds them.
struct PoseTrack {
  std::vector<double> timestamps_s;
  std::vector<Eigen::Matrix4d> matrices;
};
using PoseTracks = std::map<std::string, PoseTrack>;

PoseTracks TracksOf(const Sequence& sequence) {
  PoseTracks tracks;
  for (const SequenceFrame& frame : sequence.frames()) {
    for (const SequenceTransform& transform : frame.transforms) {
      tracks[transform.name].timestamps_s.push_back(frame.timestamp_s);
      tracks[transform.name].matrices.push_back(transform.matrix);
    }
  }
  return tracks;
}

bool IsNrrd(const std::string& path) {
  return path.size() > 5 && path.substr(path.size() - 5) == ".nrrd";
}

// "rec.igs.mha: 81 frames; Slicer: 9 sequences (EmBodyToTracker 81, ...)", for the log.
std::string Summary(const std::string& path, std::size_t frames,
                    const SlicerLoadedSequences& loaded) {
  std::ostringstream line;
  line << fs::path(path).filename().string() << ": " << frames
       << " frames; Slicer: " << loaded.bySource.size() << " sequences (";
  const char* separator = "";
  for (const auto& [source, sequence] : loaded.bySource) {
    line << separator << source << " " << sequence.matrices.size();
    separator = ", ";
  }
  line << ")";
  return line.str();
}

// Slicer's sequences are `expected`, one per transform, all its frames in order.
void ExpectSlicerHolds(const PoseTracks& expected, const SlicerLoadedSequences& loaded) {
  EXPECT_EQ(loaded.createdNodes, static_cast<int>(expected.size()));
  EXPECT_EQ(loaded.sceneSequenceNodes, static_cast<int>(expected.size()));
  ASSERT_EQ(loaded.bySource.size(), expected.size());
  for (const auto& [name, track] : expected) {
    SCOPED_TRACE(name);
    const auto found = loaded.bySource.find(name);
    ASSERT_NE(found, loaded.bySource.end()) << "Slicer has no sequence of " << name;
    const testing::SlicerTransformSequence& items = found->second;
    ASSERT_EQ(items.matrices.size(), track.matrices.size());
    int badMatrices = 0;
    int badIndices = 0;
    std::string firstBad;
    for (std::size_t i = 0; i < track.matrices.size(); ++i) {
      const double matrixError = (items.matrices[i] - track.matrices[i]).cwiseAbs().maxCoeff();
      const double indexError_s =
          std::abs(std::atof(items.indexValues[i].c_str()) - track.timestamps_s[i]);
      if (!(matrixError <= kMatrixTolerance)) ++badMatrices;
      if (!(indexError_s <= kIndexTolerance_s)) ++badIndices;
      if (firstBad.empty() &&
          (!(matrixError <= kMatrixTolerance) || !(indexError_s <= kIndexTolerance_s))) {
        firstBad = "item " + std::to_string(i) + ": index " + items.indexValues[i] +
                   " for t = " + std::to_string(track.timestamps_s[i]) + " s, matrix off by " +
                   std::to_string(matrixError);
      }
    }
    EXPECT_EQ(badMatrices, 0) << firstBad;
    EXPECT_EQ(badIndices, 0) << firstBad;
  }
}

// Slicer loads `path` as EMTrust's ReadSequence reads it; returns what EMTrust read.
Sequence ExpectSlicerLoadsAsWeRead(const std::string& path) {
  SCOPED_TRACE(path);
  Sequence ours = ReadSequence(path);
  const SlicerLoadedSequences loaded = ReadWithSlicer(path, IsNrrd(path));
  std::cout << "[ slicer   ] " << Summary(path, ours.frameCount(), loaded) << "\n";
  EXPECT_GT(ours.frameCount(), 0u);
  ExpectSlicerHolds(TracksOf(ours), loaded);
  return ours;
}

// Two loads of the same recording give the same sequences: index values and matrices.
void ExpectSameSequences(const SlicerLoadedSequences& a, const SlicerLoadedSequences& b) {
  ASSERT_EQ(a.bySource.size(), b.bySource.size());
  for (const auto& [source, sequence] : a.bySource) {
    SCOPED_TRACE(source);
    const auto other = b.bySource.find(source);
    ASSERT_NE(other, b.bySource.end());
    EXPECT_EQ(sequence.indexValues, other->second.indexValues);
    ASSERT_EQ(sequence.matrices.size(), other->second.matrices.size());
    for (std::size_t i = 0; i < sequence.matrices.size(); ++i) {
      EXPECT_LE((sequence.matrices[i] - other->second.matrices[i]).cwiseAbs().maxCoeff(),
                kMatrixTolerance)
          << "item " << i;
    }
  }
}

class SlicerSequenceReader : public ::testing::Test {
 protected:
  void SetUp() override {
    // A parameterised test's name has a '/': one folder level, removed whole.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    folder_ =
        fs::temp_directory_path() / ("emtrust_slicer_seq_" + std::to_string(getpid()) + "_" + name);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::string Path(const std::string& name) const { return (folder_ / name).string(); }

  // Runs `emtrust <arguments>`; fails the test unless it exits with 0.
  void Emtrust(const std::string& arguments) const {
    int exitCode = -1;
    const std::string output = RunEmtrust(arguments, &exitCode);
    ASSERT_EQ(exitCode, 0) << "emtrust " << arguments << "\n" << output;
  }

  void Simulate(const std::string& output, const std::string& options = "") const {
    Emtrust("simulate --scenario freehand --duration 2 --seed 3 " + options + " --output " +
            Path(output));
  }

  fs::path folder_;
};

TEST_F(SlicerSequenceReader, SimulatedRecordingAndItsImageRecordings) {
  ASSERT_NO_FATAL_FAILURE(Simulate("rec.igs.mha"));
  for (const char* name : {"rec.igs.mha", "rec_Ultrasound.igs.mha", "rec_Laparoscope.igs.mha"}) {
    ASSERT_TRUE(fs::exists(Path(name))) << name;
    ExpectSlicerLoadsAsWeRead(Path(name));
  }
}

TEST_F(SlicerSequenceReader, TrackerOnlySimulationAsMetaIoAndAsNrrdLoadsTheSame) {
  ASSERT_NO_FATAL_FAILURE(Simulate("rec.igs.mha", "--no-images"));
  ASSERT_NO_FATAL_FAILURE(Simulate("rec.igs.nrrd", "--no-images"));
  const Sequence metaIo = ExpectSlicerLoadsAsWeRead(Path("rec.igs.mha"));
  const Sequence nrrd = ExpectSlicerLoadsAsWeRead(Path("rec.igs.nrrd"));
  EXPECT_FALSE(metaIo.geometry().HasPixels()) << "tracker-only";
  EXPECT_EQ(metaIo.frameCount(), nrrd.frameCount());
  ExpectSameSequences(ReadWithSlicer(Path("rec.igs.mha"), false),
                      ReadWithSlicer(Path("rec.igs.nrrd"), true));
}

TEST_F(SlicerSequenceReader, DetectsOutputRecordingsWithTheResultTransforms) {
  ASSERT_NO_FATAL_FAILURE(
      Simulate("rec.igs.mha", "--no-images --truth-calibration " + Path("truth.xml")));
  for (const char* output : {"detected.igs.mha", "detected.igs.nrrd"}) {
    ASSERT_NO_FATAL_FAILURE(Emtrust("detect " + Path("rec.igs.mha") + " --calibration " +
                                    Path("truth.xml") + " --output " + Path(output)));
    ExpectSlicerLoadsAsWeRead(Path(output));
    const SlicerLoadedSequences loaded = ReadWithSlicer(Path(output), IsNrrd(output));
    for (const char* result : {"ShaftToTracker", "TipToTracker", "TipRedundToTracker"}) {
      EXPECT_TRUE(loaded.bySource.count(result)) << output << " has no " << result;
    }
  }
}

TransformMessage Pose(const std::string& name, double t, int step, Metadata metadata = {}) {
  TransformMessage pose;
  pose.deviceName = name;
  pose.timestamp_s = t;
  pose.transform.linear() =
      Eigen::AngleAxisd(0.1 * step + name.size(), Eigen::Vector3d(1, 2, 3).normalized())
          .toRotationMatrix();
  pose.transform.translation() << 100.0 / 3.0 * step, -1200.123456789 + step, 1e-7 * step;
  pose.metadata = std::move(metadata);
  return pose;
}

// What `emtrust run --record` writes, through its recorder: two tools sampled together, a third
// every other frame, poses PLUS would call INVALID and MISSING (Slicer's reader has no status:
// they are items like the others), a STRING longer than Slicer's 1000-character line buffer.
// Read while recording (after a Flush the header names the separate .igs.raw) and after Close.
TEST_F(SlicerSequenceReader, MessageRecordersFileWhileRecordingAndAfterClose) {
  const std::string path = Path("recorded.igs.mha");
  MessageRecorder recorder(path);
  PoseTracks recorded;
  const auto record = [&](const TransformMessage& pose) {
    recorder.Record(pose);
    recorded[pose.deviceName].timestamps_s.push_back(pose.timestamp_s);
    recorded[pose.deviceName].matrices.push_back(pose.transform.matrix());
  };
  constexpr int kFrames = 40;
  for (int step = 0; step < kFrames; ++step) {
    const double t = 1234.5678901 + 0.0251 * step;
    record(Pose("ProbeToTracker", t, step));
    record(Pose("ReferenceToTracker", t, step,
                {{"TransformStatus", step % 7 == 3 ? "INVALID" : "OK"}}));
    if (step % 2 == 0) {
      record(Pose("StylusToTracker", t, step, {{"TransformValid", step % 4 == 0 ? "1" : "0"}}));
    }
    if (step == 5) recorder.Record(StringMessage{"Note", t, std::string(2500, 'x') + "=y", {}});
    if (step == kFrames / 2 - 1) {
      recorder.Flush();
      SCOPED_TRACE("while recording");
      ExpectSlicerHolds(recorded, ReadWithSlicer(path, false));
      ExpectSlicerLoadsAsWeRead(path);
    }
  }
  recorder.Close();
  EXPECT_EQ(recorder.skipped(), 0u);
  ExpectSlicerHolds(recorded, ReadWithSlicer(path, false));
  const Sequence ours = ExpectSlicerLoadsAsWeRead(path);
  EXPECT_EQ(ours.frameCount(), static_cast<std::size_t>(kFrames));
}

// Where Slicer's sequences stop following the file: it indexes items by the timestamp printed
// with 3 decimals, so samples of one transform less than a millisecond apart (a tracker above
// 1 kHz) share one item, the later pose replacing the earlier. EMTrust keeps all of them.
TEST_F(SlicerSequenceReader, SamplesLessThanAMillisecondApartShareOneSlicerItem) {
  const std::string path = Path("fast.igs.mha");
  MessageRecorder recorder(path);
  for (const auto& [t, step] : {std::pair{10.0001, 0}, {10.0004, 1}, {10.0101, 2}}) {
    recorder.Record(Pose("ProbeToTracker", t, step));
  }
  recorder.Close();
  EXPECT_EQ(ReadSequence(path).frameCount(), 3u);
  const auto probe = ReadWithSlicer(path, false).bySource.at("ProbeToTracker");
  EXPECT_EQ(probe.indexValues, (std::vector<std::string>{"10.000", "10.010"}));
  ASSERT_EQ(probe.matrices.size(), 2u);
  EXPECT_LE((probe.matrices[0] - Pose("ProbeToTracker", 10.0004, 1).transform.matrix())
                .cwiseAbs()
                .maxCoeff(),
            kMatrixTolerance);
}

// PLUS's own recordings are the baseline; EMTrust's re-write of each, as .igs.mha and as
// .igs.nrrd, loads in Slicer as the same sequences as the original.
class SlicerReadsPlusRecording : public SlicerSequenceReader,
                                 public ::testing::WithParamInterface<const char*> {};

TEST_P(SlicerReadsPlusRecording, AsItIsAndAsEmtrustRewritesIt) {
  EMTRUST_REQUIRE_PLUS_DATA(original, GetParam());
  const Sequence ours = ExpectSlicerLoadsAsWeRead(original);
  const SlicerLoadedSequences plus = ReadWithSlicer(original, IsNrrd(original));
  EXPECT_FALSE(plus.bySource.empty());
  for (const char* rewritten : {"rewritten.igs.mha", "rewritten.igs.nrrd"}) {
    SCOPED_TRACE(rewritten);
    WriteSequence(Path(rewritten), ours);
    ExpectSlicerLoadsAsWeRead(Path(rewritten));
    ExpectSameSequences(plus, ReadWithSlicer(Path(rewritten), IsNrrd(rewritten)));
  }
}

INSTANTIATE_TEST_SUITE_P(
    PlusFiles, SlicerReadsPlusRecording,
    ::testing::Values("NwirePhantomFreehand.igs.mha", "NwirePhantomFreehand.igs.nrrd",
                      "fCal_Test_Calibration_3NWires.igs.mha",
                      "WaterTankBottomTranslationTrackerBuffer-trimmed.igs.mha",
                      "TransformInterpolationTest.igs.mha"),
    [](const ::testing::TestParamInfo<const char*>& info) {
      std::string name = info.param;
      for (char& c : name) {
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      }
      return name;
    });

}  // namespace
}  // namespace emtrust
