# Logic/Simulation/Render: the simulator's laparoscope frames and B-scans (README.md here gives
# the image models and their numbers).
emtrust_add_library(emtrust_render
  SOURCES
    BScanTruth.cc
    CylinderOutline.cc
    LaparoscopeRenderer.cc
    RayTable.cc
    SpeckleTile.cc
    TissueBackground.cc
    UltrasoundRenderer.cc
  DEPENDS emtrust_vision emtrust_geometry Eigen3::Eigen
  PRIVATE_DEPENDS ${OpenCV_LIBS})
target_include_directories(emtrust_render SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# Per-pixel loops over a frame at ≥ 5x real time: they gain from -O3 as the Core hot paths do.
target_compile_options(emtrust_render PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
