emtrust_add_test(emtrust_emfield_test
  SOURCES
    DipoleFieldTest.cc
    PlateDistortionTest.cc
    PoseSolverTest.cc
    RodDistortionTest.cc
  DEPENDS emtrust_emfield)

emtrust_add_test(emtrust_emfield_allocation_test
  SOURCES
    MeasuredPoseAllocationTest.cc
    ../../Support/AllocationCounter.cc
  DEPENDS emtrust_emfield)
