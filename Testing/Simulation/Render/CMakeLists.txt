# The sample scenes shared by the render tests, the sample writer and the benchmark.
emtrust_add_library(emtrust_render_samples
  SOURCES
    SampleScenes.cc
  DEPENDS emtrust_render)

# Writes sample frames as PNG files to look at (into the folder given, never into the sources).
add_executable(emtrust_render_pngs RenderSamplesMain.cc)
target_link_libraries(emtrust_render_pngs PRIVATE emtrust_render_samples ${OpenCV_LIBS}
                                                  opencv_imgcodecs emtrust_warnings)
target_include_directories(emtrust_render_pngs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

emtrust_add_test(emtrust_render_test
  SOURCES
    LaparoscopeRendererTest.cc
    UltrasoundRendererTest.cc
    ../../Support/AllocationCounter.cc
  DEPENDS emtrust_render_samples ${OpenCV_LIBS})
target_include_directories(emtrust_render_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
