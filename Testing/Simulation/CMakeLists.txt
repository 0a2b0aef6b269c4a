add_subdirectory(EmField)
add_subdirectory(World)
