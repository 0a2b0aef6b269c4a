# emtrust_plusconfig: PLUS configuration XML (device sets, CoordinateDefinitions, EMTrust element)
# and EMTrust's calibration files, which are PLUS configuration files too.
emtrust_add_library(emtrust_plusconfig
  SOURCES
    CalibrationExtras.cc
    CalibrationFile.cc
    CalibrationSummary.cc
    PlusConfiguration.cc
  DEPENDS emtrust_tracking
  PRIVATE_DEPENDS tinyxml2::tinyxml2)
