# Google Benchmark programs. Report figures as ratios to a baseline measured in the same run.
function(emtrust_add_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} benchmark::benchmark emtrust_warnings)
endfunction()

emtrust_add_benchmark(emtrust_tracking_benchmark
  SOURCES
    TrackingBenchmark.cc
    ../Support/AllocationCounter.cc
  DEPENDS emtrust_tracking emtrust_synthetic)

# Hand-eye calibration against OpenCV; shares the accuracy study with the accuracy test.
emtrust_add_benchmark(emtrust_handeye_benchmark
  SOURCES
    HandEyeBenchmark.cc
  DEPENDS emtrust_handeye_accuracy ${OpenCV_LIBS})
target_include_directories(emtrust_handeye_benchmark SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Reflector-line detection against OpenCV's Canny + HoughLinesP on the same synthetic B-scan.
emtrust_add_benchmark(emtrust_reflectorline_benchmark
  SOURCES
    ReflectorLineBenchmark.cc
    ../Vision/SyntheticBScan.cc
  DEPENDS emtrust_vision ${OpenCV_LIBS})
target_include_directories(emtrust_reflectorline_benchmark PRIVATE "${PROJECT_SOURCE_DIR}/Testing")
target_include_directories(emtrust_reflectorline_benchmark SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Temporal calibration on PLUS's water-tank tracker buffer; baseline: a one-pass 1 ms search.
emtrust_add_benchmark(emtrust_temporal_benchmark
  SOURCES
    TemporalBenchmark.cc
  DEPENDS emtrust_pipeline emtrust_testsupport)

# Reading a large PLUS tracker buffer; baseline: reading its bytes.
emtrust_add_benchmark(emtrust_sequence_benchmark
  SOURCES
    SequenceReadBenchmark.cc
  DEPENDS emtrust_sequence emtrust_testsupport)

# The simulator's laparoscope frames and B-scans; baselines: cv::remap of a frame through the same
# lens, cv::GaussianBlur of the same B-scan.
emtrust_add_benchmark(emtrust_render_benchmark
  SOURCES
    RenderBenchmark.cc
    ../Simulation/Render/SampleScenes.cc
  DEPENDS emtrust_render ${OpenCV_LIBS})
target_include_directories(emtrust_render_benchmark PRIVATE
                           "${PROJECT_SOURCE_DIR}/Testing/Simulation/Render")
target_include_directories(emtrust_render_benchmark SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The world simulator's tracking as a multiple of real time; baseline: the bare EM pose solve.
emtrust_add_benchmark(emtrust_world_benchmark
  SOURCES
    WorldBenchmark.cc
  DEPENDS emtrust_world)

# Device-server broadcast to 10 loopback clients; baseline: the same to one client.
emtrust_add_benchmark(emtrust_devices_server_benchmark
  SOURCES
    DevicesServerBenchmark.cc
  DEPENDS emtrust_igtl)

# Single-wall ultrasound calibration on 40 views; baseline: its plain linear start.
emtrust_add_benchmark(emtrust_ultrasound_calibration_benchmark
  SOURCES
    UltrasoundCalibrationBenchmark.cc
  DEPENDS emtrust_calibration emtrust_synthetic)

# The live simulator with B-scans and video, as a multiple of real time; baseline: its tracking
# alone in the same run.
emtrust_add_benchmark(emtrust_simulator_benchmark
  SOURCES
    SimulatorBenchmark.cc
  DEPENDS emtrust_live)

# The vision-based correction per frame; baseline: full-frame Canny + HoughLinesP on the same frame.
emtrust_add_benchmark(emtrust_vision_correction_benchmark
  SOURCES
    VisionCorrectionBenchmark.cc
  DEPENDS emtrust_vision_correction emtrust_tip_scene)

# The online pipeline per tracking sample and per overlaid video frame; baselines: the bare
# DistrustMonitor per sample, a memcpy of the frame.
emtrust_add_benchmark(emtrust_online_pipeline_benchmark
  SOURCES
    OnlinePipelineBenchmark.cc
  DEPENDS emtrust_online_rig emtrust_scene)

# The IMAGE codec on RGB laparoscope frames; baselines: igtl::ImageMessage's pack and unpack, and
# the library's crc64, on the same frame.
emtrust_add_benchmark(emtrust_image_codec_benchmark
  SOURCES
    ImageCodecBenchmark.cc
  DEPENDS emtrust_igtl emtrust_igtl_library_image)

# The `emtrust run` bridge as a child process between an upstream server and a downstream client on
# loopback: latency per tracking sample and video frame, memory growth over a long run, recovery
# after the upstream's return. Baselines: the same messages straight from the upstream server to a
# client (one hop); a bare client with run's retry options reconnecting.
emtrust_add_benchmark(emtrust_bridge_benchmark
  SOURCES
    BridgeBenchmark.cc
    BridgeRecoveryBenchmark.cc
    BridgeSetup.cc
    BridgeTraffic.cc
    ../Cli/ChildProcess.cc
  DEPENDS emtrust_online_rig emtrust_igtl emtrust_plusconfig emtrust_report)
target_include_directories(emtrust_bridge_benchmark PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cli")
target_compile_definitions(emtrust_bridge_benchmark PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_bridge_benchmark emtrust)

# evaluate's and detect's peak memory by the recording's length (20 s against 60 s and 10 min),
# evaluate --jobs 2 against --jobs 1 on 4 recordings; each command a process of its own.
emtrust_add_benchmark(emtrust_evaluate_scale_benchmark
  SOURCES
    EvaluateScaleBenchmark.cc
    ../Cli/ChildProcess.cc)
target_include_directories(emtrust_evaluate_scale_benchmark PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/Cli")
target_compile_definitions(emtrust_evaluate_scale_benchmark PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_evaluate_scale_benchmark emtrust)

# The distrust plot widget per appended 40 Hz sample and per repaint; baseline: a full redraw of
# the 30 s window's history in the same run (offscreen, no display needed).
if(EMTRUST_BUILD_HOST)
  emtrust_add_benchmark(emtrust_plot_benchmark
    SOURCES
      PlotBenchmark.cc
    DEPENDS emtrust_widgets)
endif()

# The host's VTK views (needs a display: run under xvfb-run with LIBGL_ALWAYS_SOFTWARE=1; not in
# CTest): the 3D view with a new B-scan texture per frame and the video view at 720 × 576;
# baseline: a render of an empty renderer of the same size.
if(EMTRUST_BUILD_HOST)
  emtrust_add_benchmark(emtrust_views_benchmark
    SOURCES
      ViewsBenchmark.cc
      ../Views/ViewFeeds.cc
    DEPENDS emtrust_views emtrust_host emtrust_online_rig emtrust_live emtrust_devices Qt5::Test
            VTK::GUISupportQt VTK::RenderingCore VTK::RenderingOpenGL2)
  target_include_directories(emtrust_views_benchmark PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Views")
  vtk_module_autoinit(TARGETS emtrust_views_benchmark MODULES VTK::RenderingOpenGL2)
endif()

# EMTrustHost's window on the in-process simulator (needs a display: run under xvfb-run with
# LIBGL_ALWAYS_SOFTWARE=1; not in CTest): each view's redraws per second against the display's
# refresh rate, and every state plotted, no message dropped.
if(EMTRUST_BUILD_HOST)
  add_executable(emtrust_host_window_benchmark HostWindowBenchmark.cc)
  target_link_libraries(emtrust_host_window_benchmark PRIVATE emtrust_host_app benchmark::benchmark
                        emtrust_warnings)
  vtk_module_autoinit(TARGETS emtrust_host_window_benchmark MODULES ${VTK_LIBRARIES})
endif()
