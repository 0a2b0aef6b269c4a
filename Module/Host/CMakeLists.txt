# EMTrustHost: the standalone Qt/VTK application, installed next to `emtrust`. Its window is a
# library of its own, for the window benchmark.
add_library(emtrust_host_app STATIC
  HostArguments.cc
  HostWindow.cc)
set_target_properties(emtrust_host_app PROPERTIES AUTOMOC ON)
target_include_directories(emtrust_host_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(emtrust_host_app
  PUBLIC emtrust_views emtrust_widgets emtrust_host
  PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json emtrust_warnings)

add_executable(EMTrustHost main.cc)
target_link_libraries(EMTrustHost PRIVATE emtrust_host_app emtrust_warnings)
vtk_module_autoinit(TARGETS EMTrustHost MODULES ${VTK_LIBRARIES})
install(TARGETS EMTrustHost RUNTIME DESTINATION bin)
