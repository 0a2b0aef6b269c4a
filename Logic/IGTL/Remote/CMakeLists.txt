# emtrust_remote: PLUS's remote control (PlusServerRemoteControl, Slicer's Plus Remote) on an
# IgtlServer: commands parsed, dispatched to handlers and answered to the client that asked, and
# the handlers of the commands PlusServer answers.
emtrust_add_library(emtrust_remote
  SOURCES
    CaptureCommands.cc
    CommandDispatcher.cc
    CommandService.cc
    IdCommands.cc
    RemoteCommand.cc
    TransformCommands.cc
  DEPENDS emtrust_igtl emtrust_plusconfig emtrust_sequence
  PRIVATE_DEPENDS tinyxml2::tinyxml2)
