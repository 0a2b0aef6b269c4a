# Logic/Vision: the camera model and image analysis in plain C++ (no OpenCV needed at run time;
# ImageBufferMat.h is a header for code that links OpenCV itself).
emtrust_add_library(emtrust_vision
  SOURCES
    BScanOverlay.cc
    CameraModel.cc
    PointTarget.cc
    ReflectorLine.cc
    TelescopeRotation.cc
  DEPENDS emtrust_geometry)
target_compile_options(emtrust_vision PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

# The vision-based correction of the tip (paper eq. 5–9): OpenCV's Canny and Hough inside a
# region of interest around the EM-predicted tip; the edge selection itself is plain Eigen. The
# marker segmentation of the overlay evaluation (Table 3) shares its OpenCV.
emtrust_add_library(emtrust_vision_correction
  SOURCES
    MarkerSegmenter.cc
    TipEdgeSelection.cc
    TipSegmenter.cc
    VisionCorrection.cc
  DEPENDS emtrust_vision ${OpenCV_LIBS})
target_include_directories(emtrust_vision_correction SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(emtrust_vision_correction PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)

# Camera calibration: intrinsics from chessboard or circle-grid views (OpenCV) and CameraToLapBody
# by the project's hand-eye solver (the telescope's rotation is in emtrust_vision).
emtrust_add_library(emtrust_camera_calibration
  SOURCES
    CameraCalibration.cc
  DEPENDS emtrust_vision emtrust_calibration ${OpenCV_LIBS})
target_include_directories(emtrust_camera_calibration SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
