emtrust_add_test(emtrust_geometry_test
  SOURCES
    RigidTransformTest.cc
    TransformNameTest.cc
  DEPENDS emtrust_geometry)

add_subdirectory(Calibration)
