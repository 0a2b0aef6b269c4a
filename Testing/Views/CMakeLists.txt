# The VTK views on a real scene model fed by the real online pipeline (the synthetic rig of the
# pipeline's tests, or the live simulator), checked by their pixels. They need OpenGL: each
# program runs under Xvfb with Mesa's software renderer, discovery included
# (CROSSCOMPILING_EMULATOR), and saves its screenshots as PNG in this build folder.
add_executable(emtrust_views_test
  ViewsTestMain.cc
  ViewFeeds.cc
  ViewPixels.cc
  SceneViewTest.cc
  HostSessionViewsTest.cc
  SimulatorViewsTest.cc
  VideoViewTest.cc)
target_link_libraries(emtrust_views_test PRIVATE
  emtrust_views emtrust_host emtrust_online_rig emtrust_live emtrust_devices GTest::gtest Qt5::Test
  VTK::GUISupportQt VTK::RenderingCore VTK::RenderingOpenGL2 emtrust_warnings)
set_target_properties(emtrust_views_test PROPERTIES
  CROSSCOMPILING_EMULATOR "xvfb-run;-a;-s;-screen 0 1600x1200x24")
vtk_module_autoinit(TARGETS emtrust_views_test MODULES VTK::RenderingOpenGL2)
gtest_discover_tests(emtrust_views_test DISCOVERY_TIMEOUT 120
  PROPERTIES TIMEOUT 300 ENVIRONMENT "LIBGL_ALWAYS_SOFTWARE=1")

# The views' geometry and style, in Logic: no OpenGL needed.
emtrust_add_test(emtrust_scene_shapes_test
  SOURCES SceneShapesTest.cc
  DEPENDS emtrust_scene emtrust_world)
