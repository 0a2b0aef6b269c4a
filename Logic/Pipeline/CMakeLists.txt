# Logic/Pipeline: the online logic behind a host-neutral interface, and its offline twin that
# runs over recordings.
emtrust_add_library(emtrust_pipeline
  SOURCES
    HandEyeCapture.cc
    HandEyeSolve.cc
    HoldWindow.cc
    IgtlSceneSink.cc
    MessageRecorder.cc
    OnlinePipeline.cc
    OnlinePipelineImages.cc
    OnlineSettings.cc
    RecordedPose.cc
    RecordingDetector.cc
    RecordingSignal.cc
    TipBodySolve.cc
    TipDistrustCalibration.cc
    TipSearch.cc
    UltrasoundFrames.cc
    UpstreamTiming.cc
  DEPENDS emtrust_tracking emtrust_temporal emtrust_sequence emtrust_calibration emtrust_vision
          emtrust_plusconfig emtrust_igtl)

# The vision-based correction over a recorded video (detect, the evaluation's overlay table):
# apart, so that the online logic above stays free of OpenCV.
emtrust_add_library(emtrust_recording_vision
  SOURCES
    RecordingVision.cc
  DEPENDS emtrust_pipeline emtrust_vision_correction)
