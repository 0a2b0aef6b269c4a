// emtrust calibrate camera FOLDER|RECORDING --calibration CALIB.xml [--json]
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "CameraViews.h"
#include "Commands.h"
#include "Core/Geometry/InputError.h"
#include "IO/Config/CalibrationFile.h"
#include "JsonWriter.h"
#include "Vision/CameraCalibration.h"

namespace emtrust::cli {
namespace {

struct CameraArguments {
  std::string input;
  int everyNth = 1;
  std::string calibration;
  std::string pattern = "chessboard";
  CalibrationBoard board;
  bool json = false;
  CameraCalibrationOptions options;
};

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
  std::vector<std::vector<cv::Point2f>> views;
  std::vector<Rigid3> lapBodyToTracker;
  std::optional<Rigid3> firstTelescopeToLapBody;
  cv::Size size;
  int seen = 0;
  ForEachCameraView(arguments.input, arguments.everyNth, [&](const CameraView& view) {
    ++seen;
    if (size.area() == 0) size = view.grey.size();
    if (view.grey.size() != size) {
      throw InputError(view.name, "image size",
                       std::to_string(size.width) + " x " + std::to_string(size.height),
                       std::to_string(view.grey.cols) + " x " + std::to_string(view.grey.rows));
    }
    const std::optional<std::vector<cv::Point2f>> points = FindBoard(view.grey, arguments.board);
    if (!points) {
      std::fprintf(stderr, "emtrust calibrate: %s: board not found; image skipped\n",
                   view.name.c_str());
      return;
    }
    // The telescope is held at one angle during calibration: its first pose is the reference.
    if (views.empty() && view.telescopeToTracker) {
      firstTelescopeToLapBody = view.lapBodyToTracker.inverse() * *view.telescopeToTracker;
    }
    views.push_back(*points);
    lapBodyToTracker.push_back(view.lapBodyToTracker);
  });
  std::optional<CameraIntrinsicsResult> fitted;
  CameraToLapBodyResult extrinsics;
  try {
    fitted =
        CalibrateIntrinsics(views, arguments.board, size.width, size.height, arguments.options);
    extrinsics = CalibrateCameraToLapBody(lapBodyToTracker, fitted->boardToCamera);
  } catch (const InputError& error) {
    throw InputError(arguments.input + ": " + error.what());
  }
  const CameraIntrinsicsResult& intrinsics = *fitted;
  PlusConfiguration configuration = std::filesystem::exists(arguments.calibration)
                                        ? PlusConfiguration::Load(arguments.calibration)
                                        : PlusConfiguration();
  EMTrustCalibration calibration = ReadCalibration(configuration);
  calibration.camera = IntrinsicsOf(intrinsics.camera);
  calibration.cameraToLapBody = extrinsics.cameraToLapBody;
  if (firstTelescopeToLapBody) calibration.telescopeToLapBody = firstTelescopeToLapBody;
  WriteCalibration(calibration, &configuration);
  configuration.Save(arguments.calibration);
  const CameraModel& c = intrinsics.camera;
  std::fprintf(stderr,
               "emtrust calibrate: %zu of %d views used; f = (%.2f %.2f) px, c = (%.2f %.2f) px, "
               "k1 %.4f k2 %.4f; reprojection RMS %.3f px\nemtrust calibrate: CameraToLapBody "
               "residual RMS %.3f mm, %.3f deg\nemtrust calibrate: wrote %s\n",
               views.size(), seen, c.fx_px(), c.fy_px(), c.cx_px(), c.cy_px(), c.distortion().k1,
               c.distortion().k2, intrinsics.reprojectionRms_px, extrinsics.residualRms_mm,
               extrinsics.residualRms_deg, arguments.calibration.c_str());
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
      "(Image, LapBodyToTracker_m00..m33[, TelescopeToTracker_m00..m33] per image), or from a "
      "PLUS sequence file of laparoscope frames with those transforms (the board still in the "
      "Tracker frame): intrinsics and distortion (OpenCV), CameraToLapBody "
      "(hand-eye), and the telescope's reference pose.");
  command
      ->add_option("INPUT", arguments->input,
                   "Folder of images with poses.csv, or a PLUS sequence file of grey or RGB "
                   "frames with LapBodyToTracker (and TelescopeToTracker)")
      ->required()
      ->check(CLI::ExistingPath);
  command->add_option("--every", arguments->everyNth, "Use every Nth frame of a sequence file")
      ->capture_default_str();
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
