# Layers, lowest first (ARCHITECTURE §3): each depends only on those above it in this list.
add_subdirectory(Core)
add_subdirectory(IO)
add_subdirectory(Vision)
add_subdirectory(IGTL)
add_subdirectory(Simulation)
add_subdirectory(Pipeline)
add_subdirectory(Report)
add_subdirectory(Scene)
