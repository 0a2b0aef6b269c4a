# Tests inside the real 3D Slicer (CTest label SlicerApp), built only as a Slicer extension
# (Slicer_DIR): Slicer 5.2.2's application, SlicerOpenIGTLink and EMTrust's module as
# scripts/build-slicer.sh and scripts/build.sh make them, under Xvfb with Mesa's software GL.
#  - emtrust_slicer_app_test: Slicer's application started in the test program as SlicerApp's
#    main() starts it, the tests then run in it (Slicer's own way of testing modules in C++);
#  - emtrust_slicer_run_test: the application itself (SlicerApp-real) as a user starts it: the
#    README's scripts/slicer-demo.sh, and EMTrust's extension archive installed as the Extensions
#    Manager installs one.
find_package(nlohmann_json 3 REQUIRED)
# One variable only: gtest_discover_tests passes a list property's items as separate words, so
# that only the first arrived (the scripts then built into ./build, not this folder). The rest
# of the environment the test programs set themselves (SlicerAppMain.cc, SlicerRunTest.cc).
set(slicer_app_env "SLICER_HOME=${Slicer_DIR}")
set(emtrust_slicer_modules "${PROJECT_BINARY_DIR}/${Slicer_QTLOADABLEMODULES_LIB_DIR}")
get_filename_component(slicer_source_dir "${Slicer_CMAKE_DIR}" DIRECTORY)
# SlicerOpenIGTLink's modules sit beside its libraries; its build tree holds its archive.
set(openigtlink_slicer_modules "$<TARGET_FILE_DIR:vtkSlicerOpenIGTLinkIFModuleMRML>")
get_filename_component(openigtlink_package_dir "${SlicerOpenIGTLink_DIR}" DIRECTORY)

add_executable(emtrust_slicer_app_test
  SlicerAppMain.cc
  SlicerApp.cc
  ModulePanelTest.cc
  OpenIgtLinkIfSessionTest.cc
  PlusRemoteTest.cc
  SceneTest.cc
  ../Cli/ChildProcess.cc)
target_include_directories(emtrust_slicer_app_test PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/Cli"
  "${PROJECT_SOURCE_DIR}/Module/Slicer"
  "${PROJECT_BINARY_DIR}/Module/Slicer"
  "${PROJECT_SOURCE_DIR}/Logic/Slicer"
  "${PROJECT_BINARY_DIR}/Module/Slicer/Logic")
# Slicer's, CTK's and SlicerOpenIGTLink's headers are not ours to keep warning-free.
target_include_directories(emtrust_slicer_app_test SYSTEM PRIVATE
  ${Slicer_Base_INCLUDE_DIRS} ${Slicer_Libs_INCLUDE_DIRS} ${Slicer_ModuleMRML_INCLUDE_DIRS}
  ${Slicer_ModuleLogic_INCLUDE_DIRS} ${Slicer_ModuleWidgets_INCLUDE_DIRS}
  "${slicer_source_dir}/Applications/SlicerApp" "${Slicer_DIR}/Applications/SlicerApp"
  ${vtkSlicerOpenIGTLinkIFModuleMRML_INCLUDE_DIRS} ${vtkSlicerPlusRemoteModuleMRML_INCLUDE_DIRS}
  ${OpenIGTLinkIO_INCLUDE_DIRS} ${OpenIGTLink_INCLUDE_DIRS})
target_link_libraries(emtrust_slicer_app_test PRIVATE
  qSlicerApp vtkSlicerEMTrustModuleLogic qSlicerEMTrustModule vtkSlicerOpenIGTLinkIFModuleMRML
  vtkSlicerPlusRemoteModuleMRML emtrust_mrml emtrust_host emtrust_report emtrust_sequence
  GTest::gtest emtrust_warnings)
target_compile_definitions(emtrust_slicer_app_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_SLICER_MODULES="${emtrust_slicer_modules}"
  SLICER_OPENIGTLINK_MODULES="${openigtlink_slicer_modules}")
add_dependencies(emtrust_slicer_app_test emtrust)
set_target_properties(emtrust_slicer_app_test PROPERTIES
  CROSSCOMPILING_EMULATOR "xvfb-run;-a;-s;-screen 0 1600x1000x24 +extension GLX")
gtest_discover_tests(emtrust_slicer_app_test DISCOVERY_TIMEOUT 120
  PROPERTIES TIMEOUT 600 LABELS SlicerApp ENVIRONMENT "${slicer_app_env}")

add_executable(emtrust_slicer_run_test
  SlicerRunTest.cc
  ../Cli/ChildProcess.cc)
target_include_directories(emtrust_slicer_run_test PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Cli")
target_include_directories(emtrust_slicer_run_test SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(emtrust_slicer_run_test PRIVATE
  emtrust_vision emtrust_tracking ${OpenCV_LIBS} nlohmann_json::nlohmann_json GTest::gtest_main
  emtrust_warnings)
target_compile_definitions(emtrust_slicer_run_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>"
  EMTRUST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EMTRUST_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SLICER_APP="${Slicer_DIR}/bin/SlicerApp-real"
  SLICER_REVISION="${Slicer_REVISION}"
  SLICER_EXTENSIONS_DIRNAME="${Slicer_EXTENSIONS_DIRNAME}"
  SLICER_OPENIGTLINK_PACKAGE_DIR="${openigtlink_package_dir}")
add_dependencies(emtrust_slicer_run_test emtrust qSlicerEMTrustModule)
gtest_discover_tests(emtrust_slicer_run_test DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 900 LABELS SlicerApp RUN_SERIAL TRUE ENVIRONMENT "${slicer_app_env}")
