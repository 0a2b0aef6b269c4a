# Logic/Host: what every host runs — the upstream link (OpenIGTLink or the simulator in this
# process), the pipeline's tracking and image threads, the downstream server, the recording,
# and the guided hand-eye capture.
emtrust_add_library(emtrust_host
  SOURCES
    OnlineSession.cc
  DEPENDS emtrust_scene emtrust_pipeline emtrust_igtl emtrust_devices emtrust_live emtrust_world
          emtrust_vision_correction emtrust_calibration)
