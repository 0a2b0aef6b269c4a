# The `emtrust` command-line tool.
add_executable(emtrust
  main.cc
  CalibrateCommand.cc
  CsvWriter.cc
  DetectCommand.cc
  DetectionOutput.cc
  DevicesCommand.cc
  JsonWriter.cc
  Progress.cc
  RecordingInput.cc
  TemporalCommand.cc)
target_include_directories(emtrust PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(emtrust PRIVATE emtrust_devices emtrust_pipeline emtrust_calibration emtrust_plusconfig
                                      emtrust_sequence emtrust_temporal emtrust_vision CLI11::CLI11
                                      emtrust_warnings)
