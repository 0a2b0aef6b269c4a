# Widgets: the Qt5 widgets shared by the standalone host (Module/Host) and the Slicer panel, and
# the VTK views. They read the scene model (Logic/Scene) and set the session (Logic/Host); all
# behaviour stays in those tested layers. Forms are in Resources/UI, icons in Resources/Icons.
set(EMTRUST_UI_DIR "${PROJECT_SOURCE_DIR}/Resources/UI")

# emtrust_add_widget_library(NAME SOURCES ... DEPENDS ...): a static Qt library of this folder,
# with moc, uic (forms from Resources/UI) and rcc.
function(emtrust_add_widget_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  set_target_properties(${name} PROPERTIES
    AUTOMOC ON AUTOUIC ON AUTORCC ON AUTOUIC_SEARCH_PATHS "${EMTRUST_UI_DIR}"
    POSITION_INDEPENDENT_CODE ON)
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}/Widgets")
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} PRIVATE emtrust_warnings)
endfunction()

# The widgets, one source per line.
emtrust_add_widget_library(emtrust_widgets
  SOURCES
    qSlicerEMTrustCalibrationWidget.cc
  DEPENDS Qt5::Widgets emtrust_host emtrust_pipeline emtrust_plusconfig)
