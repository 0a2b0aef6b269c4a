# Widgets: the Qt5 widgets shared by the standalone host (Module/Host) and the Slicer panel, and
# the VTK views. They read the scene model (Logic/Scene) and set the session (Logic/Host); all
# behaviour stays in those tested layers. Forms are in Resources/UI, icons in Resources/Icons.
set(EMTRUST_UI_DIR "${PROJECT_SOURCE_DIR}/Resources/UI")

# emtrust_add_widget_library(NAME SOURCES ... [FORMS name.ui ...] DEPENDS ...): a static Qt
# library of this folder, with moc, rcc, and uic for its forms (file names in Resources/UI).
# The forms get explicit uic rules rather than AUTOUIC: with Ninja, AUTOUIC writes a changed
# form's header after the compile step has been judged up to date, so an edit took two builds.
function(emtrust_add_widget_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;FORMS;DEPENDS" ${ARGN})
  list(TRANSFORM ARG_FORMS PREPEND "${EMTRUST_UI_DIR}/")
  qt5_wrap_ui(form_headers ${ARG_FORMS})
  add_library(${name} STATIC ${ARG_SOURCES} ${form_headers})
  set_target_properties(${name} PROPERTIES
    AUTOMOC ON AUTORCC ON POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}/Widgets"
                             PRIVATE "${CMAKE_CURRENT_BINARY_DIR}")
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} PRIVATE emtrust_warnings)
endfunction()

# The panels (Qt only, no VTK), one line per widget; the qrc brings the icons.
set(EMTRUST_WIDGETS_SOURCES
  qSlicerEMTrustCalibrationWidget.cc
  qSlicerEMTrustConnectionWidget.cc
  qSlicerEMTrustDistrustPlotRing.cc
  qSlicerEMTrustDistrustPlotWidget.cc
  qSlicerEMTrustResources.cc
  qSlicerEMTrustSettingsWidget.cc
  qSlicerEMTrustStateWidget.cc
  qSlicerEMTrustThresholds.cc
  "${PROJECT_SOURCE_DIR}/Resources/qSlicerEMTrustModule.qrc")
set(EMTRUST_WIDGETS_FORMS
  qSlicerEMTrustCalibrationWidget.ui
  qSlicerEMTrustConnectionWidget.ui
  qSlicerEMTrustSettingsWidget.ui
  qSlicerEMTrustStateWidget.ui)
emtrust_add_widget_library(emtrust_widgets
  SOURCES ${EMTRUST_WIDGETS_SOURCES}
  FORMS ${EMTRUST_WIDGETS_FORMS}
  DEPENDS Qt5::Widgets emtrust_scene emtrust_host emtrust_pipeline emtrust_plusconfig)

add_subdirectory(Views)
