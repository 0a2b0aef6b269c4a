# vtkSlicerEMTrustModuleLogic: the module logic Slicer's application holds, glue over
# Logic/MRML's MrmlModuleCore, and the reading of OpenIGTLinkIF's message time stamps. Built only
# with a Slicer build tree (Slicer_DIR) and SlicerOpenIGTLink (README "3D Slicer").
project(vtkSlicer${MODULE_NAME}ModuleLogic)
set(KIT ${PROJECT_NAME})
set(${KIT}_EXPORT_DIRECTIVE "VTK_SLICER_${MODULE_NAME_UPPER}_MODULE_LOGIC_EXPORT")
set(${KIT}_INCLUDE_DIRECTORIES
  "${PROJECT_SOURCE_DIR}/.."
  ${vtkSlicerOpenIGTLinkIFModuleMRML_INCLUDE_DIRS}
  ${OpenIGTLinkIO_INCLUDE_DIRS}
  ${OpenIGTLink_INCLUDE_DIRS})
set(${KIT}_SRCS
  OpenIgtLinkIfMessageTime.cc
  OpenIgtLinkIfMessageTime.h
  vtkSlicer${MODULE_NAME}Logic.cc
  vtkSlicer${MODULE_NAME}Logic.h)
# EMTrust's own libraries are static and linked privately: the library's interface, which Slicer
# exports for other extensions (Slicer_EXTENSION_GENERATE_CONFIG), names only Slicer's and
# OpenIGTLinkIF's libraries. Their symbols stay inside (--exclude-libs): the module library has
# its own copy of what its panel uses, and neither binds to the other's.
set(${KIT}_TARGET_LIBRARIES
  LINK_PRIVATE emtrust_mrml
  LINK_PUBLIC vtkSlicerOpenIGTLinkIFModuleMRML)
SlicerMacroBuildModuleLogic(
  NAME ${KIT}
  EXPORT_DIRECTIVE ${${KIT}_EXPORT_DIRECTIVE}
  INCLUDE_DIRECTORIES ${${KIT}_INCLUDE_DIRECTORIES}
  SRCS ${${KIT}_SRCS}
  TARGET_LIBRARIES ${${KIT}_TARGET_LIBRARIES})
target_link_options(${KIT} PRIVATE "LINKER:--exclude-libs,ALL")
