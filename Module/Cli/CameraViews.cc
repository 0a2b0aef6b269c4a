#include "CameraViews.h"

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"
#include "Pipeline/RecordedPose.h"
#include "RecordingInput.h"

namespace emtrust::cli {
namespace {

// One row of FOLDER/poses.csv: the image file and the optical poses when it was taken.
struct PoseRow {
  std::string image;
  Rigid3 lapBodyToTracker = Rigid3::Identity();
  std::optional<Rigid3> telescopeToTracker;
};

std::vector<std::string> Cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream stream(line);
  std::string cell;
  while (std::getline(stream, cell, ',')) cells.push_back(cell);
  return cells;
}

Rigid3 MatrixAt(const std::vector<std::string>& cells, std::size_t first,
                const std::string& where) {
  Eigen::Matrix4d m;
  for (int k = 0; k < 16; ++k) {
    double value = 0.0;
    if (!ParseNumber(cells[first + std::size_t(k)], &value)) {
      throw InputError(where, "matrix cell " + std::to_string(k), "a number",
                       cells[first + std::size_t(k)]);
    }
    m(k / 4, k % 4) = value;
  }
  return MakeRigid(m, where);
}

// Columns: Image, LapBodyToTracker_m00 … _m33 (row-major) and optionally TelescopeToTracker_m00
// … _m33: 17 or 33 cells per row.
std::vector<PoseRow> ReadPoses(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw InputError(path, "file", "a readable CSV file", "cannot open it");
  std::string line;
  std::getline(file, line);
  const std::size_t columns = Cells(line).size();
  if (columns != 17 && columns != 33) {
    throw InputError(path, "header",
                     "Image, LapBodyToTracker_m00..m33[, TelescopeToTracker_m00..m33]",
                     std::to_string(columns) + " columns");
  }
  std::vector<PoseRow> rows;
  for (int number = 2; std::getline(file, line); ++number) {
    if (line.empty()) continue;
    const std::vector<std::string> cells = Cells(line);
    const std::string where = path + ": line " + std::to_string(number);
    if (cells.size() != columns) {
      throw InputError(where, "cells", std::to_string(columns), std::to_string(cells.size()));
    }
    PoseRow row{cells[0], MatrixAt(cells, 1, where), std::nullopt};
    if (columns == 33) row.telescopeToTracker = MatrixAt(cells, 17, where);
    rows.push_back(row);
  }
  return rows;
}

void VisitFolder(const std::string& folderPath, const CameraViewVisitor& visit) {
  const std::filesystem::path folder(folderPath);
  for (const PoseRow& row : ReadPoses((folder / "poses.csv").string())) {
    CameraView view;
    view.name = (folder / row.image).string();
    view.grey = cv::imread(view.name, cv::IMREAD_GRAYSCALE);
    if (view.grey.empty()) {
      throw InputError(view.name, "image", "a readable image", "cannot read it");
    }
    view.lapBodyToTracker = row.lapBodyToTracker;
    view.telescopeToTracker = row.telescopeToTracker;
    visit(view);
  }
}

void VisitRecording(const std::string& path, int everyNth, const CameraViewVisitor& visit) {
  SequenceStream recording = OpenRecording(path, "calibrate");
  const ImageGeometry& geometry = recording.geometry();
  if (!geometry.HasPixels() || geometry.elementType != ElementType::kUInt8 ||
      (geometry.components != 1 && geometry.components != 3)) {
    throw InputError(path, "image", "8-bit grey or RGB frames", "no such frames");
  }
  RequireTransforms(recording.withoutPixels(), path, {"LapBodyToTracker"});
  const int rows = int(geometry.height), columns = int(geometry.width);
  const int type = geometry.components == 3 ? CV_8UC3 : CV_8UC1;
  for (std::size_t i = 0; i < recording.frameCount(); i += std::size_t(everyNth)) {
    const SequenceFrame& frame = recording.frame(i);
    if (frame.imageStatus == ImageStatus::kInvalid) continue;
    CameraView view;
    view.name = path + ": frame " + std::to_string(i);
    std::string problem;
    if (!IsValid(
            RecordedPose(frame, i, "LapBodyToTracker", path, &view.lapBodyToTracker, &problem))) {
      continue;
    }
    Rigid3 telescope;
    if (IsValid(RecordedPose(frame, i, "TelescopeToTracker", path, &telescope, &problem))) {
      view.telescopeToTracker = telescope;
    }
    const cv::Mat pixels(rows, columns, type, const_cast<std::uint8_t*>(recording.FramePixels(i)));
    if (type == CV_8UC3) {
      cv::cvtColor(pixels, view.grey, cv::COLOR_RGB2GRAY);
    } else {
      view.grey = pixels.clone();  // the stream's buffer holds the next frame next
    }
    visit(view);
  }
}

}  // namespace

void ForEachCameraView(const std::string& input, int everyNth, const CameraViewVisitor& visit) {
  if (everyNth < 1) throw InputError("--every", "", "a frame step >= 1", std::to_string(everyNth));
  if (std::filesystem::is_directory(input)) {
    VisitFolder(input, visit);
  } else {
    VisitRecording(input, everyNth, visit);
  }
}

}  // namespace emtrust::cli
