# Logic/Simulation/Live: the world seen by its imaging devices (B-scans, laparoscope video),
# the live simulator behind `emtrust devices`, and the image recordings of `emtrust simulate`.
# Above World, Render and the device server's DeviceSource interface, which therefore know
# nothing of each other.
emtrust_add_library(emtrust_live
  SOURCES
    ImageRecordings.cc
    OverlayPhantom.cc
    SimulatorSource.cc
    WorldImaging.cc
  DEPENDS emtrust_world emtrust_render emtrust_devices emtrust_sequence)
# Builds scenes per frame for renderers that must run at several times real time.
target_compile_options(emtrust_live PRIVATE $<$<NOT:$<CONFIG:Debug>>:-O3>)
