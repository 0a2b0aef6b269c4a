#pragma once

namespace CLI {
class App;
}  // namespace CLI

namespace emtrust::cli {

// Each verb of the `emtrust` tool registers its subcommand, options and action here.
void AddCalibrateCommand(CLI::App& app);
void AddDetectCommand(CLI::App& app);
void AddDevicesCommand(CLI::App& app);
void AddEvaluateCommand(CLI::App& app);
void AddReportCommand(CLI::App& app);
void AddRunCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);
// `calibrate temporal`, a subcommand of `calibrate` (TemporalCommand.cc).
void AddTemporalCommand(CLI::App& calibrate);
// `calibrate ultrasound` (UltrasoundCommand.cc).
void AddUltrasoundCommand(CLI::App& calibrate);
// `calibrate tipaxis` (TipAxisCommand.cc) and `calibrate camera` (CameraCommand.cc).
void AddTipAxisCommand(CLI::App& calibrate);
void AddTipBodyCommand(CLI::App& calibrate);
void AddBendingCommand(CLI::App& calibrate);
void AddCameraCommand(CLI::App& calibrate);

}  // namespace emtrust::cli
