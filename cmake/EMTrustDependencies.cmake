# Every third-party package EMTrust uses comes from Debian (scripts/install-deps.sh).
# Layers find what they need here once, so that the versions and wrappers are in one place.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres 2.0 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)

find_package(ZLIB REQUIRED)
# ITK is not used: its MetaIO and NRRD readers accept truncated PLUS recordings as valid and read
# NRRD sequences as multi-component 2D images (measured in Logic/IO/Sequence/README.md).

# OpenCV: the hand-eye baselines of the accuracy tests and benchmarks (and, later, vision).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)

if(EMTRUST_BUILD_TESTING OR EMTRUST_BUILD_BENCHMARKS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(EMTRUST_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The host side (Widgets/, the EMTrustHost application): Qt5 and VTK 9 with its Qt support, from
# Debian. Only Widgets, Module/Host and their tests see them; Logic never does.
option(EMTRUST_BUILD_HOST "Build the Qt/VTK widgets and the EMTrustHost application" ON)
if(EMTRUST_BUILD_HOST)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Test)
  find_package(VTK 9 REQUIRED COMPONENTS
    CommonCore CommonDataModel CommonTransforms FiltersSources FiltersCore ImagingCore
    InteractionStyle RenderingCore RenderingOpenGL2 RenderingAnnotation RenderingFreeType
    GUISupportQt)
endif()

# Slicer's MRML core (Slicer v5.2.2's Libs/MRML/Core, from ../shared/slicer, built once by its
# build.sh; scripts/build.sh passes the folder it prints): Logic/MRML and its tests are built with
# it, and left out, saying so, without it. Slicer itself (Slicer_DIR, a Slicer build tree) is
# needed only for the loadable module's glue classes (Logic/Slicer, Module/Slicer).
# As a Slicer extension (Slicer_DIR), the MRML core inside that Slicer build is used instead.
set(SlicerMRMLCore_DIR "" CACHE PATH "Slicer's MRML core build folder (../shared/slicer/build.sh)")
set(EMTRUST_HAVE_MRML OFF)
if(Slicer_FOUND)
  set(SlicerMRMLCore_INCLUDE_DIRS ${EMTRUST_SLICER_MRML_INCLUDE_DIRS})
  set(EMTRUST_HAVE_MRML ON)
elseif(SlicerMRMLCore_DIR)
  find_package(SlicerMRMLCore CONFIG REQUIRED PATHS "${SlicerMRMLCore_DIR}" NO_DEFAULT_PATH)
  set(EMTRUST_HAVE_MRML ON)
else()
  message(STATUS "Logic/MRML left out: no Slicer MRML core (give -DSlicerMRMLCore_DIR=...; "
                 "scripts/build.sh does when ../shared/slicer is present)")
endif()
