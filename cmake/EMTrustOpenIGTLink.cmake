# OpenIGTLink 1.11 (Debian's libopenigtlink-dev) exports no CMake target, only variables, and its
# OpenIGTLink_USE_FILE adds -ftemplate-depth-50, which breaks Eigen. So the variables are read
# here once and wrapped into one imported target; nothing else uses them.
# As a Slicer extension, EMTrust shares Slicer's process with SlicerOpenIGTLink and so takes its
# OpenIGTLink (3.1, already found by SlicerOpenIGTLinkConfig.cmake): two libraries of the same
# symbols in one process would bind each call to whichever was loaded first.
include_guard(GLOBAL)

find_package(Threads REQUIRED)
if(SlicerOpenIGTLink_FOUND)  # its configuration has read OpenIGTLink's
  # Its C layer (igtl_header.h, igtl_image.h, …) is a library of its own there.
  foreach(name OpenIGTLink igtlutil)
    find_library(EMTRUST_SLICER_${name}_LIBRARY
      NAMES ${name}
      HINTS ${OpenIGTLink_LIBRARY_DIRS}
      NO_DEFAULT_PATH
      REQUIRED)
  endforeach()
  set(libraries "${EMTRUST_SLICER_OpenIGTLink_LIBRARY};${EMTRUST_SLICER_igtlutil_LIBRARY}")
else()
  find_package(OpenIGTLink REQUIRED NO_MODULE PATHS /usr/lib/openigtlink)
  find_library(EMTRUST_OPENIGTLINK_LIBRARY
    NAMES ${OpenIGTLink_LIBRARIES}
    HINTS ${OpenIGTLink_LIBRARY_DIRS}
    REQUIRED)
  set(libraries "${EMTRUST_OPENIGTLINK_LIBRARY}")
endif()
# The files themselves, for the fuzz targets' separate build (Testing/Fuzz).
set(EMTRUST_OPENIGTLINK_LIBRARIES "${libraries}" CACHE INTERNAL "OpenIGTLink's library files")

# GLOBAL: the test folder links it too (the real-peer client), and static libraries carry it on.
add_library(emtrust::OpenIGTLink INTERFACE IMPORTED GLOBAL)
# SYSTEM: the library's headers do not pass -Wpedantic, and they are not ours to fix.
set_target_properties(emtrust::OpenIGTLink PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}"
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}"
  INTERFACE_LINK_LIBRARIES "${EMTRUST_OPENIGTLINK_LIBRARIES};${CMAKE_THREAD_LIBS_INIT}")
