# Logic/Simulation: the built-in magneto-optic world simulator, one library per part.
add_subdirectory(EmField)
add_subdirectory(Render)
add_subdirectory(World)
add_subdirectory(Live)
