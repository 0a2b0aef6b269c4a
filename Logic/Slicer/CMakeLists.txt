# vtkSlicerEMTrustModuleLogic: the module logic Slicer's application holds, glue over
# Logic/MRML's MrmlModuleCore. Built only with a Slicer build tree (Slicer_DIR); never compiled on
# our machines (README "3D Slicer").
project(vtkSlicer${MODULE_NAME}ModuleLogic)
set(KIT ${PROJECT_NAME})
set(${KIT}_EXPORT_DIRECTIVE "VTK_SLICER_${MODULE_NAME_UPPER}_MODULE_LOGIC_EXPORT")
set(${KIT}_INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/..")
set(${KIT}_SRCS
  vtkSlicer${MODULE_NAME}Logic.cc
  vtkSlicer${MODULE_NAME}Logic.h)
set(${KIT}_TARGET_LIBRARIES emtrust_mrml)
SlicerMacroBuildModuleLogic(
  NAME ${KIT}
  EXPORT_DIRECTIVE ${${KIT}_EXPORT_DIRECTIVE}
  INCLUDE_DIRECTORIES ${${KIT}_INCLUDE_DIRECTORIES}
  SRCS ${${KIT}_SRCS}
  TARGET_LIBRARIES ${${KIT}_TARGET_LIBRARIES})
