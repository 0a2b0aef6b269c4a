# Warning flags for EMTrust's own targets (not applied to third-party headers,
# which come in as SYSTEM include directories).
add_library(emtrust_warnings INTERFACE)
target_compile_options(emtrust_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(EMTRUST_WARNINGS_AS_ERRORS)
  target_compile_options(emtrust_warnings INTERFACE -Werror)
endif()

# emtrust_add_library(NAME SOURCES ... DEPENDS ...): a static library of one layer,
# with the repository's Logic/ folder as its include root.
function(emtrust_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_include_directories(${name} PUBLIC "${PROJECT_SOURCE_DIR}/Logic")
  target_link_libraries(${name} PUBLIC ${ARG_DEPENDS} PRIVATE emtrust_warnings ${ARG_PRIVATE_DEPENDS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
