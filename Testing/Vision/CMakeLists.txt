# Synthetic B-scans (seeded speckle, reflector, reverberation, blobs) shared with the benchmark.
emtrust_add_library(emtrust_synthetic_bscan
  SOURCES
    SyntheticBScan.cc)

emtrust_add_test(emtrust_vision_test
  SOURCES
    BScanOverlayTest.cc
    PointTargetTest.cc
    ReflectorLineTest.cc
    ../Support/AllocationCounter.cc
  DEPENDS emtrust_vision emtrust_synthetic_bscan)

# The real water-tank recording; writes the frames it checks, line drawn, when
# EMTRUST_REFLECTOR_PNG_DIR is set (to look at them).
emtrust_add_test(emtrust_vision_plusdata_test
  SOURCES
    ReflectorLinePlusDataTest.cc
  DEPENDS emtrust_vision emtrust_sequence ${OpenCV_LIBS} opencv_imgcodecs)
target_include_directories(emtrust_vision_plusdata_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# The camera model against OpenCV's projectPoints and undistortPoints.
emtrust_add_test(emtrust_cameramodel_test
  SOURCES
    CameraModelTest.cc
  DEPENDS emtrust_vision ${OpenCV_LIBS})
target_include_directories(emtrust_cameramodel_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

# Rendered tip views with ground truth, shared by the vision correction's test and benchmark.
emtrust_add_library(emtrust_tip_scene
  SOURCES
    TipScene.cc
  DEPENDS emtrust_render)
target_include_directories(emtrust_tip_scene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

# The vision-based correction on rendered laparoscope frames (LaparoscopeRenderer).
emtrust_add_test(emtrust_vision_correction_test
  SOURCES
    VisionCorrectionTest.cc
  DEPENDS emtrust_vision_correction emtrust_tip_scene)

# Camera calibration on rendered chessboards (BoardRenderer: known intrinsics and distortion),
# and the telescope model against the simulator's.
emtrust_add_test(emtrust_camera_calibration_test
  SOURCES
    BoardRenderer.cc
    CameraCalibrationTest.cc
  DEPENDS emtrust_camera_calibration emtrust_world)

# The reference marker's segmentation (Table 3) on the simulator's rendered frames and on
# synthetic noisy discs; writes the frames it checks when EMTRUST_MARKER_PNG_DIR is set.
emtrust_add_test(emtrust_marker_segmenter_test
  SOURCES
    MarkerSegmenterTest.cc
    ../Support/AllocationCounter.cc
  DEPENDS emtrust_vision_correction emtrust_live ${OpenCV_LIBS} opencv_imgcodecs)
target_include_directories(emtrust_marker_segmenter_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
