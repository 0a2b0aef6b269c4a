add_subdirectory(Sequence)
add_subdirectory(Config)
