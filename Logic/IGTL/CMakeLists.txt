# Logic/IGTL: OpenIGTLink codecs, server and client (ARCHITECTURE §3).
include(EMTrustOpenIGTLink)

emtrust_add_library(emtrust_igtl
  SOURCES
    BufferPool.cc
    CommandCodec.cc
    Crc64.cc
    Crc64Folding.cc
    DecodeError.cc
    HostPort.cc
    IgtlClient.cc
    IgtlServer.cc
    ImageCodec.cc
    MessageCodec.cc
    MessageFramer.cc
    Messages.cc
    Socket.cc
    TextCodecs.cc
    TransformCodec.cc
    Version2Codec.cc
  DEPENDS emtrust_geometry
  PRIVATE_DEPENDS emtrust::OpenIGTLink)
add_subdirectory(Devices)
add_subdirectory(Remote)
