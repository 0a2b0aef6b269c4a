add_subdirectory(EmField)
