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
