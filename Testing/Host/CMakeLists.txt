# The host session (Logic/Host) for real: the in-process simulator, loopback upstream and
# downstream, recording, tuning.
emtrust_add_test(emtrust_host_test
  SOURCES
    OnlineSessionTest.cc
  DEPENDS emtrust_host emtrust_online_rig emtrust_sequence)
