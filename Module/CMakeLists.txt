add_subdirectory(Cli)
if(EMTRUST_BUILD_HOST)
  add_subdirectory(Host)
endif()
