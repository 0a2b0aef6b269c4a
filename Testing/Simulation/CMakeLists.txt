add_subdirectory(EmField)
add_subdirectory(Render)
add_subdirectory(World)
