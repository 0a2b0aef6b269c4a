# Logic/Vision: image analysis of B-scans in plain C++ (no OpenCV needed at run time).
emtrust_add_library(emtrust_vision
  SOURCES
    ReflectorLine.cc
  DEPENDS emtrust_geometry)
target_compile_options(emtrust_vision PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
