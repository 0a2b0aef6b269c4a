# emtrust_devices: the PlusServer-style device server behind `emtrust devices` (sources, the
# transforms they serve, pacing). Above IGTL and IO both, since it serves recordings and PLUS
# device sets over OpenIGTLink.
emtrust_add_library(emtrust_devices
  SOURCES
    PlusImageMessage.cc
    DeviceList.cc
    PlusServerConfig.cc
    ReplaySource.cc
    ServePlan.cc
    StreamClock.cc
    Streamer.cc
    TransformResolver.cc
  DEPENDS emtrust_igtl emtrust_plusconfig emtrust_sequence
  PRIVATE_DEPENDS tinyxml2::tinyxml2)
