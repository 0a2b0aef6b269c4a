add_subdirectory(EmField)
add_subdirectory(Render)
add_subdirectory(World)
add_subdirectory(Live)
