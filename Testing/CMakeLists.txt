# Tests per layer, the shared test support, and the benchmarks.

# Where the real PLUS recordings live: EMTRUST_PLUS_DATA at run time, else this default
# (the workplace's shared folder beside the clone).
set(EMTRUST_DEFAULT_PLUS_DATA "${PROJECT_SOURCE_DIR}/../shared/data/plus")

add_subdirectory(Support)

# emtrust_add_test(NAME SOURCES ... DEPENDS ...): one GoogleTest program, its tests
# registered with CTest one by one.
function(emtrust_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} emtrust_testsupport GTest::gtest_main
                                        emtrust_warnings)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

if(EMTRUST_BUILD_TESTING)
  add_subdirectory(Core)
  add_subdirectory(IO)
  add_subdirectory(IGTL)
  add_subdirectory(Simulation)
  add_subdirectory(Pipeline)
  add_subdirectory(Report)
  add_subdirectory(Scene)
  add_subdirectory(Host)
  add_subdirectory(Vision)
  add_subdirectory(Cli)
  add_subdirectory(Fuzz)
  if(EMTRUST_HAVE_MRML)
    add_subdirectory(MRML)
  else()
    # Said where a user looks: one skipped test naming what is missing.
    add_test(NAME emtrust_mrml_test_skipped
             COMMAND "${CMAKE_COMMAND}" -E echo
                     "Logic/MRML tests skipped: no Slicer MRML core. scripts/build.sh builds it from "
                     "../shared/slicer when that folder is there (its README); or configure with "
                     "-DSlicerMRMLCore_DIR=FOLDER")
    set_tests_properties(emtrust_mrml_test_skipped PROPERTIES SKIP_REGULAR_EXPRESSION "skipped")
  endif()
  if(EMTRUST_BUILD_HOST)
    add_subdirectory(Widgets)
    add_subdirectory(Views)
    add_subdirectory(HostApp)
  endif()
  if(Slicer_FOUND)
    add_subdirectory(SlicerApp)
  else()
    add_test(NAME emtrust_slicer_app_test_skipped
             COMMAND "${CMAKE_COMMAND}" -E echo
                     "Tests inside 3D Slicer skipped: no Slicer build. scripts/build.sh builds one "
                     "(scripts/build-slicer.sh) when ../shared/slicer/src/CTK is there; or "
                     "configure with -DSlicer_DIR=... -DSlicerOpenIGTLink_DIR=...")
    set_tests_properties(emtrust_slicer_app_test_skipped PROPERTIES
      SKIP_REGULAR_EXPRESSION "skipped" LABELS SlicerApp)
  endif()
endif()
if(EMTRUST_BUILD_BENCHMARKS)
  add_subdirectory(Benchmarks)
endif()
if(EMTRUST_BUILD_TESTING OR EMTRUST_BUILD_BENCHMARKS)
  add_subdirectory(Soak)
endif()
