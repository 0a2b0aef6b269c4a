# OpenIGTLink 1.11 (Debian's libopenigtlink-dev) exports no CMake target, only variables, and its
# OpenIGTLink_USE_FILE adds -ftemplate-depth-50, which breaks Eigen. So the variables are read
# here once and wrapped into one imported target; nothing else uses them.
include_guard(GLOBAL)

find_package(OpenIGTLink REQUIRED NO_MODULE PATHS /usr/lib/openigtlink)
find_package(Threads REQUIRED)

find_library(EMTRUST_OPENIGTLINK_LIBRARY
  NAMES ${OpenIGTLink_LIBRARIES}
  HINTS ${OpenIGTLink_LIBRARY_DIRS}
  REQUIRED)

# GLOBAL: the test folder links it too (the real-peer client), and static libraries carry it on.
add_library(emtrust::OpenIGTLink INTERFACE IMPORTED GLOBAL)
# SYSTEM: the library's headers do not pass -Wpedantic, and they are not ours to fix.
set_target_properties(emtrust::OpenIGTLink PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}"
  INTERFACE_SYSTEM_INCLUDE_DIRECTORIES "${OpenIGTLink_INCLUDE_DIRS}"
  INTERFACE_LINK_LIBRARIES "${EMTRUST_OPENIGTLINK_LIBRARY};${CMAKE_THREAD_LIBS_INIT}")
