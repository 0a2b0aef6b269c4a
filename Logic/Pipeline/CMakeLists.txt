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
    UltrasoundFrames.cc
    UpstreamTiming.cc
  DEPENDS emtrust_tracking emtrust_temporal emtrust_sequence emtrust_calibration emtrust_vision
          emtrust_plusconfig emtrust_igtl)
