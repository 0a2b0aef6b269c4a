# End-to-end tests of the `emtrust` tool: the real binary on real files.
emtrust_add_test(emtrust_cli_test
  SOURCES
    CliTest.cc
  DEPENDS emtrust_plusconfig emtrust_sequence emtrust_synthetic_sequence)
target_compile_definitions(emtrust_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_SYNTHESIZE_EXECUTABLE="$<TARGET_FILE:emtrust_synthesize>")
add_dependencies(emtrust_cli_test emtrust emtrust_synthesize)

# `calibrate temporal` on the real water-tank recordings (skipped when absent).
emtrust_add_test(emtrust_temporal_cli_test
  SOURCES
    TemporalCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_plusconfig)
target_compile_definitions(emtrust_temporal_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_temporal_cli_test emtrust)

# `emtrust devices` over loopback: our client, misbehaving clients, SIGTERM, bad input.
emtrust_add_test(emtrust_devices_cli_test
  SOURCES
    DevicesCliTest.cc
    ChildProcess.cc
  DEPENDS emtrust_igtl emtrust_sequence emtrust_devices_testdata)
target_compile_definitions(emtrust_devices_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")
add_dependencies(emtrust_devices_cli_test emtrust)

# `calibrate ultrasound` on rendered single-wall recordings and on PLUS's N-wire recording.
emtrust_add_test(emtrust_ultrasound_cli_test
  SOURCES
    UltrasoundCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_plusconfig emtrust_sequence emtrust_synthetic_ultrasound)
target_compile_definitions(emtrust_ultrasound_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")
add_dependencies(emtrust_ultrasound_cli_test emtrust)

# `emtrust run` between `emtrust devices` (killed, restarted) or a malformed upstream and
# downstream clients; its recording after kill -9.
emtrust_add_test(emtrust_run_cli_test
  SOURCES
    RunCliTest.cc
    ChildProcess.cc
  DEPENDS emtrust_igtl emtrust_sequence emtrust_report emtrust_igtl_wire)
target_compile_definitions(emtrust_run_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_run_cli_test emtrust)

# `calibrate tipaxis` on the simulator's tip-axis session (against its true axis) and on bad input.
emtrust_add_test(emtrust_tipaxis_cli_test
  SOURCES
    TipAxisCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_plusconfig)
target_compile_definitions(emtrust_tipaxis_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_tipaxis_cli_test emtrust)

# `calibrate camera` on a folder of rendered chessboard views with known intrinsics and poses.
emtrust_add_test(emtrust_camera_cli_test
  SOURCES
    CameraCliTest.cc
    CommandRun.cc
    ../Vision/BoardRenderer.cc
  DEPENDS emtrust_plusconfig emtrust_sequence emtrust_camera_calibration opencv_imgcodecs)
target_include_directories(emtrust_camera_cli_test PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Vision")
target_compile_definitions(emtrust_camera_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_camera_cli_test emtrust)

# The main job's chain: devices (simulator, truth) → run → report, and report's refusals.
find_package(nlohmann_json 3 REQUIRED)
emtrust_add_test(emtrust_report_cli_test
  SOURCES
    ReportCliTest.cc
    ChildProcess.cc
  DEPENDS emtrust_sequence nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(emtrust_report_cli_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(emtrust_report_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")
add_dependencies(emtrust_report_cli_test emtrust)

# `emtrust run` against upstreams that behave as real PlusServers: `devices` sending PLUS's
# float-jittered image spacing into `run --record` (also on PLUS's N-wire recording).
emtrust_add_test(emtrust_upstream_cli_test
  SOURCES
    UpstreamCliTest.cc
    ChildProcess.cc
  DEPENDS emtrust_igtl emtrust_sequence emtrust_plusconfig)
target_compile_definitions(emtrust_upstream_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_upstream_cli_test emtrust)

# `emtrust devices` driven by PLUS's remote control over loopback: device and channel ids,
# recording to sequence files, GetTransform/UpdateTransform changing what is served.
emtrust_add_test(emtrust_remote_control_cli_test
  SOURCES
    RemoteControlCliTest.cc
    ChildProcess.cc
  DEPENDS emtrust_igtl emtrust_igtl_wire emtrust_sequence emtrust_devices_testdata)
target_compile_definitions(emtrust_remote_control_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_SIMULATOR_CONFIG="${PROJECT_SOURCE_DIR}/PlusConfig/PlusDeviceSet_Server_EMTrust_Simulator.xml")
add_dependencies(emtrust_remote_control_cli_test emtrust)

# `emtrust evaluate` on a simulated recording with its truth, against `detect`; its refusals;
# its report.html rendered by headless Chromium (skipped without one).
find_program(EMTRUST_CHROMIUM NAMES chromium chromium-browser)
emtrust_add_test(emtrust_evaluate_cli_test
  SOURCES
    EvaluateCliTest.cc
    EvaluatePageCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_sequence nlohmann_json::nlohmann_json opencv_imgcodecs)
target_include_directories(emtrust_evaluate_cli_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(emtrust_evaluate_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_CHROMIUM="${EMTRUST_CHROMIUM}")
add_dependencies(emtrust_evaluate_cli_test emtrust)

# `evaluate --jobs` against a serial run, byte for byte; a video cut short in `detect` and
# `evaluate`.
emtrust_add_test(emtrust_streaming_cli_test
  SOURCES
    StreamingCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_sequence)
target_compile_definitions(emtrust_streaming_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_streaming_cli_test emtrust)

# `calibrate tipbody` on the simulator's hand-eye session (against its true TipToTipBody) and on
# recordings it must refuse.
emtrust_add_test(emtrust_tipbody_cli_test
  SOURCES
    TipBodyCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_plusconfig emtrust_sequence)
target_compile_definitions(emtrust_tipbody_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_tipbody_cli_test emtrust)

# `emtrust detect` with the vision-based correction on a simulated recording with video, against
# the truth and against RecordingVision run in the test; its refusals.
emtrust_add_test(emtrust_detect_vision_cli_test
  SOURCES
    DetectVisionCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_recording_vision emtrust_sequence emtrust_plusconfig)
target_compile_definitions(emtrust_detect_vision_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_detect_vision_cli_test emtrust)

# `emtrust evaluate`'s Table 3 on a simulated paper-protocol recording with its video.
emtrust_add_test(emtrust_evaluate_overlay_cli_test
  SOURCES
    EvaluateOverlayCliTest.cc
    CommandRun.cc
  DEPENDS nlohmann_json::nlohmann_json)
target_compile_definitions(emtrust_evaluate_overlay_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_evaluate_overlay_cli_test emtrust)

# `calibrate bending` on the simulator's bending sweep (against its true section) and on a
# straight tip it must refuse.
emtrust_add_test(emtrust_bending_cli_test
  SOURCES
    BendingCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_plusconfig)
target_compile_definitions(emtrust_bending_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_bending_cli_test emtrust)

# The bending model end to end: sweep → calibrate bending → detect and evaluate (paper protocol).
emtrust_add_test(emtrust_tip_estimator_cli_test
  SOURCES
    TipEstimatorCliTest.cc
    CommandRun.cc
  DEPENDS emtrust_plusconfig nlohmann_json::nlohmann_json)
target_compile_definitions(emtrust_tip_estimator_cli_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_tip_estimator_cli_test emtrust)
