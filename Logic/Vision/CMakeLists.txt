# Logic/Vision: the camera model and image analysis in plain C++ (no OpenCV needed at run time;
# ImageBufferMat.h is a header for code that links OpenCV itself).
emtrust_add_library(emtrust_vision
  SOURCES
    BScanOverlay.cc
    CameraModel.cc
    PointTarget.cc
    ReflectorLine.cc
  DEPENDS emtrust_geometry)
target_compile_options(emtrust_vision PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
