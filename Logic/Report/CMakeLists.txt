# Logic/Report: a downstream client's view of `emtrust run` — the results it received, judged
# against the simulator's truth, written as a report folder (PNG snapshots and plot, CSV,
# Markdown and JSON summaries, a self-contained HTML page) — and the page of `emtrust evaluate`.
find_package(nlohmann_json 3 REQUIRED)
emtrust_add_library(emtrust_report
  SOURCES
    Base64.cc
    DetectionJson.cc
    DistrustPlot.cc
    EstimatorTable.cc
    HtmlReport.cc
    HtmlTables.cc
    HtmlText.cc
    OverlayErrors.cc
    OverlayEvaluation.cc
    RecordingEvaluation.cc
    ReportFolder.cc
    ResultLog.cc
    RocJson.cc
    RocPlot.cc
    RunEvaluation.cc
    SummaryView.cc
    ThresholdSentence.cc
    TrustStatus.cc
    TruthTrack.cc
  DEPENDS emtrust_pipeline emtrust_tracking emtrust_vision emtrust_vision_correction emtrust_sequence
          emtrust_igtl
          nlohmann_json::nlohmann_json
  PRIVATE_DEPENDS ${OpenCV_LIBS})
target_include_directories(emtrust_report SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
