# The `emtrust` command-line tool.
find_package(nlohmann_json 3 REQUIRED)  # `evaluate`'s summary
add_executable(emtrust
  main.cc
  CalibrateCommand.cc
  CsvWriter.cc
  DetectCommand.cc
  DetectionOutput.cc
  DetectVision.cc
  DevicesCommand.cc
  DevicesRemote.cc
  EvaluateCommand.cc
  EvaluateOverlay.cc
  EvaluateRecordings.cc
  JsonWriter.cc
  Progress.cc
  ProgressBar.cc
  RecordingInput.cc
  ReportCommand.cc
  RunCommand.cc
  SimulateCommand.cc
  StopSignal.cc
  TemporalCommand.cc
  UltrasoundCommand.cc
  VirtualCapture.cc
  TipAxisCommand.cc
  TipBodyCommand.cc
  BendingCommand.cc
  CameraCommand.cc
  CameraViews.cc)
target_include_directories(emtrust PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(emtrust PRIVATE emtrust_host emtrust_devices emtrust_remote emtrust_live emtrust_pipeline emtrust_report emtrust_calibration
                                      emtrust_plusconfig emtrust_sequence emtrust_temporal
                                      emtrust_world emtrust_vision emtrust_camera_calibration
                                      emtrust_vision_correction emtrust_recording_vision
                                      opencv_imgcodecs CLI11::CLI11 nlohmann_json::nlohmann_json
                                      emtrust_warnings)
# The simulator's device-set file in the source tree, the default of `emtrust simulate --config`.
target_compile_definitions(emtrust PRIVATE
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")
install(TARGETS emtrust RUNTIME DESTINATION bin)
