# qSlicerEMTrustModule: EMTrust as a Slicer loadable module (the factory and the panel), built
# with Slicer's macros against a Slicer build tree (Slicer_DIR) and SlicerOpenIGTLink only
# (README "3D Slicer"). The panel hosts the shared widgets of Widgets/.
emtrust_slicer_python_wrapping()
set(MODULE_NAME EMTrust)
set(MODULE_TITLE "EMTrust")
string(TOUPPER ${MODULE_NAME} MODULE_NAME_UPPER)

add_subdirectory("${PROJECT_SOURCE_DIR}/Logic/Slicer" "${CMAKE_CURRENT_BINARY_DIR}/Logic")

set(MODULE_EXPORT_DIRECTIVE "Q_SLICER_QTMODULES_${MODULE_NAME_UPPER}_EXPORT")
set(MODULE_INCLUDE_DIRECTORIES
  "${PROJECT_SOURCE_DIR}/Logic/Slicer"
  "${CMAKE_CURRENT_BINARY_DIR}/Logic")
set(MODULE_SRCS
  qSlicer${MODULE_NAME}Module.cc
  qSlicer${MODULE_NAME}Module.h
  qSlicer${MODULE_NAME}ModuleWidget.cc
  qSlicer${MODULE_NAME}ModuleWidget.h
  qSlicer${MODULE_NAME}Startup.cc
  qSlicer${MODULE_NAME}Startup.h
  qSlicer${MODULE_NAME}SceneReport.cc
  qSlicer${MODULE_NAME}SceneReport.h)
set(MODULE_MOC_SRCS
  qSlicer${MODULE_NAME}Module.h
  qSlicer${MODULE_NAME}ModuleWidget.h
  qSlicer${MODULE_NAME}Startup.h)
set(MODULE_UI_SRCS "${PROJECT_SOURCE_DIR}/Resources/UI/qSlicer${MODULE_NAME}ModuleWidget.ui")
# emtrust_widgets brings Resources/qSlicerEMTrustModule.qrc (the icons) with it: compiled once.
# EMTrust's static libraries privately, their symbols kept inside (see Logic/Slicer).
set(MODULE_TARGET_LIBRARIES
  vtkSlicer${MODULE_NAME}ModuleLogic
  PRIVATE emtrust_widgets emtrust_mrml)

slicerMacroBuildLoadableModule(
  NAME ${MODULE_NAME}
  TITLE ${MODULE_TITLE}
  EXPORT_DIRECTIVE ${MODULE_EXPORT_DIRECTIVE}
  INCLUDE_DIRECTORIES ${MODULE_INCLUDE_DIRECTORIES}
  SRCS ${MODULE_SRCS}
  MOC_SRCS ${MODULE_MOC_SRCS}
  UI_SRCS ${MODULE_UI_SRCS}
  TARGET_LIBRARIES ${MODULE_TARGET_LIBRARIES})
target_link_options(qSlicer${MODULE_NAME}Module PRIVATE "LINKER:--exclude-libs,ALL")
