# EMTrustHost: the standalone Qt/VTK application, installed next to `emtrust`.
add_executable(EMTrustHost
  main.cc
  HostArguments.cc
  HostWindow.cc)
set_target_properties(EMTrustHost PROPERTIES AUTOMOC ON)
target_include_directories(EMTrustHost PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(EMTrustHost PRIVATE emtrust_views emtrust_widgets emtrust_host CLI11::CLI11
                                          emtrust_warnings)
vtk_module_autoinit(TARGETS EMTrustHost MODULES ${VTK_LIBRARIES})
install(TARGETS EMTrustHost RUNTIME DESTINATION bin)
