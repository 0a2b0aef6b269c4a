#include "SequenceTestSupport.h"

#include <unistd.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceReader.h"

namespace emtrust::testing {
namespace {

bool SameDouble(double a, double b) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

bool SameMatrix(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b) {
  for (int i = 0; i < 16; ++i) {
    if (!SameDouble(a(i / 4, i % 4), b(i / 4, i % 4))) return false;
  }
  return true;
}

std::vector<SequenceField> SortedByName(std::vector<SequenceField> fields) {
  std::sort(fields.begin(), fields.end(),
            [](const SequenceField& a, const SequenceField& b) { return a.name < b.name; });
  return fields;
}

bool SameFields(const std::vector<SequenceField>& a, const std::vector<SequenceField>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].name != b[i].name || a[i].value != b[i].value) return false;
  }
  return true;
}

bool SameOptional(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || SameDouble(*a, *b));
}

// Empty when frames are equal, else what differs.
std::string FrameDifference(const SequenceFrame& a, const SequenceFrame& b) {
  if (!SameDouble(a.timestamp_s, b.timestamp_s)) return "timestamp";
  if (!SameOptional(a.unfilteredTimestamp_s, b.unfilteredTimestamp_s))
    return "unfiltered timestamp";
  if (a.frameNumber != b.frameNumber) return "frame number";
  if (a.imageStatus != b.imageStatus) return "image status";
  if (!SameFields(a.fields, b.fields)) return "custom fields";
  if (a.transforms.size() != b.transforms.size()) return "transform count";
  for (std::size_t t = 0; t < a.transforms.size(); ++t) {
    const SequenceTransform& x = a.transforms[t];
    const SequenceTransform& y = b.transforms[t];
    if (x.name != y.name) return "transform " + std::to_string(t) + " name";
    if (x.status != y.status) return x.name + " status";
    if (!SameMatrix(x.matrix, y.matrix)) return x.name + " matrix";
  }
  return "";
}

Eigen::Matrix4d RandomPose(std::mt19937_64& random) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Quaterniond rotation =
      Eigen::Quaterniond(unit(random), unit(random), unit(random), unit(random)).normalized();
  Eigen::Matrix4d pose = Eigen::Matrix4d::Identity();
  pose.topLeftCorner<3, 3>() = rotation.toRotationMatrix();
  pose.topRightCorner<3, 1>() = 500.0 * Eigen::Vector3d(unit(random), unit(random), unit(random));
  return pose;
}

SequenceFrame MakeFrame(std::size_t index, std::mt19937_64& random) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  SequenceFrame frame;
  frame.timestamp_s =
      1000.0 + 0.0333 * index + std::uniform_real_distribution<double>(0, 1e-3)(random);
  frame.unfilteredTimestamp_s = frame.timestamp_s + 1e-4 / 3.0;
  frame.frameNumber = static_cast<std::int64_t>(4000 + 2 * index);
  frame.transforms.push_back({"ProbeToTracker", RandomPose(random), TransformStatus::kOk});
  Eigen::Matrix4d invalid = RandomPose(random);
  invalid(0, 1) = nan;
  invalid(3, 0) = -0.0;
  frame.transforms.push_back({"ReferenceToTracker", RandomPose(random),
                              index % 3 == 2 ? TransformStatus::kMissing : TransformStatus::kOk});
  frame.transforms.push_back({"StylusToTracker", invalid, TransformStatus::kInvalid});
  frame.imageStatus = index % 4 == 3 ? ImageStatus::kInvalid : ImageStatus::kOk;
  frame.fields.push_back({"Comment", "frame " + std::to_string(index) + " = fine"});
  frame.fields.push_back({"Stylus", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"});
  return frame;
}

}  // namespace

ImageGeometry GreyGeometry(std::size_t width, std::size_t height) {
  ImageGeometry geometry;
  geometry.width = width;
  geometry.height = height;
  return geometry;
}

Sequence MakeTestSequence(const ImageGeometry& geometry, std::size_t frameCount,
                          std::uint32_t seed) {
  std::mt19937_64 random(seed);
  Sequence sequence(geometry);
  // What PLUS writes into every header, so that nothing is added when writing.
  sequence.headerFields() = {{"AnatomicalOrientation", "RAI"},
                             {"CenterOfRotation", "0 0 0"},
                             {"UltrasoundImageOrientation", "MFA"},
                             {"UltrasoundImageType", "BRIGHTNESS"}};
  sequence.Reserve(frameCount);
  std::vector<std::uint8_t> pixels(geometry.FrameBytes());
  for (std::size_t index = 0; index < frameCount; ++index) {
    for (std::size_t i = 0; i < pixels.size(); ++i) {
      pixels[i] = static_cast<std::uint8_t>(i * 7 + index * 13 + (random() & 3));
    }
    sequence.AddFrame(MakeFrame(index, random), pixels.data());
  }
  return sequence;
}

::testing::AssertionResult SameSequence(const Sequence& expected, const Sequence& actual) {
  if (expected.geometry() != actual.geometry()) {
    return ::testing::AssertionFailure() << "geometry differs";
  }
  if (!SameFields(SortedByName(expected.headerFields()), SortedByName(actual.headerFields()))) {
    return ::testing::AssertionFailure() << "header fields differ";
  }
  if (expected.frameCount() != actual.frameCount()) {
    return ::testing::AssertionFailure()
           << "frame count " << actual.frameCount() << ", expected " << expected.frameCount();
  }
  for (std::size_t i = 0; i < expected.frameCount(); ++i) {
    const std::string difference = FrameDifference(expected.frame(i), actual.frame(i));
    if (!difference.empty()) {
      return ::testing::AssertionFailure() << "frame " << i << ": " << difference << " differs";
    }
  }
  if (expected.pixels() != actual.pixels()) return ::testing::AssertionFailure() << "pixels differ";
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult ReadFailsWith(const std::string& path,
                                         std::initializer_list<std::string_view> phrases) {
  try {
    ReadSequence(path);
  } catch (const InputError& error) {
    const std::string message = error.what();
    if (message.find(path) == std::string::npos) {
      return ::testing::AssertionFailure() << "message does not name the file: " << message;
    }
    for (const std::string_view phrase : phrases) {
      if (message.find(phrase) == std::string::npos) {
        return ::testing::AssertionFailure() << "message lacks '" << phrase << "': " << message;
      }
    }
    return ::testing::AssertionSuccess() << message;
  } catch (const std::exception& error) {
    return ::testing::AssertionFailure() << "not an InputError: " << error.what();
  }
  return ::testing::AssertionFailure() << "read " << path << " without error";
}

std::string ReadFileBytes(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << file.rdbuf();
  return bytes.str();
}

void WriteFileBytes(const std::string& path, std::string_view bytes) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string ReplacedOnce(std::string text, std::string_view from, std::string_view to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TemporaryFolder::TemporaryFolder() {
  std::string pattern =
      (std::filesystem::temp_directory_path() / "emtrust-sequence-XXXXXX").string();
  if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("cannot create " + pattern);
  path_ = pattern;
}

TemporaryFolder::~TemporaryFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace emtrust::testing
