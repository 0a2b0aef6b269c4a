// emtrust calibrate camera FOLDER --calibration CALIB.xml [--json]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "Core/Geometry/MatrixText.h"
#include "IO/Config/CalibrationFile.h"
#include "JsonWriter.h"
#include "Vision/CameraCalibration.h"

namespace emtrust::cli {
namespace {

struct CameraArguments {
  std::string folder;
  std::string calibration;
  std::string pattern = "chessboard";
  CalibrationBoard board;
  bool json = false;
  CameraCalibrationOptions options;
};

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

CameraIntrinsics IntrinsicsOf(const CameraModel& camera) {
  CameraIntrinsics intrinsics;
  intrinsics.width_px = camera.width_px();
  intrinsics.height_px = camera.height_px();
  intrinsics.focalLength_px = Eigen::Vector2d(camera.fx_px(), camera.fy_px());
  intrinsics.principalPoint_px = Eigen::Vector2d(camera.cx_px(), camera.cy_px());
  const LensDistortion& d = camera.distortion();
  intrinsics.distortion = {d.k1, d.k2, d.p1, d.p2, d.k3};
  return intrinsics;
}

void RunCamera(CameraArguments arguments) {
  if (arguments.pattern == "circles") {
    arguments.board.pattern = CalibrationBoard::Pattern::kCircleGrid;
  } else if (arguments.pattern != "chessboard") {
    throw InputError("--board", "", "chessboard or circles", arguments.pattern);
  }
  const std::filesystem::path folder(arguments.folder);
  const std::vector<PoseRow> rows = ReadPoses((folder / "poses.csv").string());
  std::vector<std::vector<cv::Point2f>> views;
  std::vector<const PoseRow*> used;
  cv::Size size;
  for (const PoseRow& row : rows) {
    const std::string path = (folder / row.image).string();
    const cv::Mat grey = cv::imread(path, cv::IMREAD_GRAYSCALE);
    if (grey.empty()) throw InputError(path, "image", "a readable image", "cannot read it");
    if (size.area() == 0) size = grey.size();
    if (grey.size() != size) {
      throw InputError(path, "image size",
                       std::to_string(size.width) + " x " + std::to_string(size.height),
                       std::to_string(grey.cols) + " x " + std::to_string(grey.rows));
    }
    if (auto points = FindBoard(grey, arguments.board)) {
      views.push_back(*points);
      used.push_back(&row);
    } else {
      std::fprintf(stderr, "emtrust calibrate: %s: board not found; image skipped\n", path.c_str());
    }
  }
  std::optional<CameraIntrinsicsResult> fitted;
  CameraToLapBodyResult extrinsics;
  std::vector<Rigid3> lapBodyToTracker;
  for (const PoseRow* row : used) lapBodyToTracker.push_back(row->lapBodyToTracker);
  try {
    fitted =
        CalibrateIntrinsics(views, arguments.board, size.width, size.height, arguments.options);
    extrinsics = CalibrateCameraToLapBody(lapBodyToTracker, fitted->boardToCamera);
  } catch (const InputError& error) {
    throw InputError(arguments.folder + ": " + error.what());
  }
  const CameraIntrinsicsResult& intrinsics = *fitted;
  PlusConfiguration configuration = std::filesystem::exists(arguments.calibration)
                                        ? PlusConfiguration::Load(arguments.calibration)
                                        : PlusConfiguration();
  EMTrustCalibration calibration = ReadCalibration(configuration);
  calibration.camera = IntrinsicsOf(intrinsics.camera);
  calibration.cameraToLapBody = extrinsics.cameraToLapBody;
  if (used.front()->telescopeToTracker) {
    // The telescope is held at one angle during calibration: its first pose is the reference.
    calibration.telescopeToLapBody =
        used.front()->lapBodyToTracker.inverse() * *used.front()->telescopeToTracker;
  }
  WriteCalibration(calibration, &configuration);
  configuration.Save(arguments.calibration);
  const CameraModel& c = intrinsics.camera;
  std::fprintf(stderr,
               "emtrust calibrate: %zu of %zu views used; f = (%.2f %.2f) px, c = (%.2f %.2f) px, "
               "k1 %.4f k2 %.4f; reprojection RMS %.3f px\nemtrust calibrate: CameraToLapBody "
               "residual RMS %.3f mm, %.3f deg\nemtrust calibrate: wrote %s\n",
               views.size(), rows.size(), c.fx_px(), c.fy_px(), c.cx_px(), c.cy_px(),
               c.distortion().k1, c.distortion().k2, intrinsics.reprojectionRms_px,
               extrinsics.residualRms_mm, extrinsics.residualRms_deg,
               arguments.calibration.c_str());
  if (arguments.json) {
    std::printf("%s\n", JsonObject()
                            .Number("ReprojectionRms_px", intrinsics.reprojectionRms_px)
                            .Matrix("CameraToLapBody", extrinsics.cameraToLapBody.matrix())
                            .Number("HandEyeResidualRms_mm", extrinsics.residualRms_mm)
                            .Number("HandEyeResidualRms_deg", extrinsics.residualRms_deg)
                            .Integer("Views", long(views.size()))
                            .str()
                            .c_str());
  }
}

}  // namespace

void AddCameraCommand(CLI::App& calibrate) {
  auto arguments = std::make_shared<CameraArguments>();
  CLI::App* command = calibrate.add_subcommand(
      "camera",
      "Calibrate the laparoscope camera from a FOLDER of board images and FOLDER/poses.csv "
      "(Image, LapBodyToTracker_m00..m33[, TelescopeToTracker_m00..m33] per image, the board "
      "still in the Tracker frame): intrinsics and distortion (OpenCV), CameraToLapBody "
      "(hand-eye), and the telescope's reference pose.");
  command->add_option("FOLDER", arguments->folder, "Folder of images with poses.csv")
      ->required()
      ->check(CLI::ExistingDirectory);
  command
      ->add_option("--calibration", arguments->calibration,
                   "Calibration file (PLUS configuration XML): the camera is added, the rest kept")
      ->required();
  command->add_option("--board", arguments->pattern, "chessboard or circles")
      ->capture_default_str();
  command->add_option("--columns", arguments->board.columns, "Inner corners (circles) per row")
      ->capture_default_str();
  command->add_option("--rows", arguments->board.rows, "Inner corners (circles) per column")
      ->capture_default_str();
  command->add_option("--spacing-mm", arguments->board.spacing_mm, "Square side (circle spacing)")
      ->capture_default_str();
  command->add_option("--min-views", arguments->options.minViews, "Fewest views with the board")
      ->capture_default_str();
  command->add_flag("--json", arguments->json, "Print a JSON summary on standard output");
  command->callback([arguments] { RunCamera(*arguments); });
}

}  // namespace emtrust::cli
