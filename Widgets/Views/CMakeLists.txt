# Widgets/Views: the VTK views of the host, the laparoscope video with its overlay and the 3D
# scene in the tracker frame. VTK stays in these sources: their public headers name Qt only.
emtrust_add_widget_library(emtrust_views
  SOURCES
    BScanPlaneProp.cc
    FieldGeneratorProp.cc
    LaparoscopeProp.cc
    TipMarkerProps.cc
    TransducerProp.cc
    TubeMesh.cc
    qSlicerEMTrustSceneView.cc
    qSlicerEMTrustVideoView.cc
  DEPENDS emtrust_scene Qt5::Widgets)
# A host of the views sets VTK's OpenGL surface format before its QApplication
# (QVTKOpenGLStereoWidget::defaultFormat()), so VTK's Qt support comes with them.
target_link_libraries(emtrust_views PUBLIC VTK::GUISupportQt)
target_link_libraries(emtrust_views PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources
  VTK::InteractionStyle VTK::RenderingAnnotation VTK::RenderingCore VTK::RenderingFreeType
  VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS emtrust_views MODULES
  VTK::InteractionStyle VTK::RenderingFreeType VTK::RenderingOpenGL2)
