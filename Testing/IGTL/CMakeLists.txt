emtrust_add_test(emtrust_igtl_codec_test
  SOURCES CodecTest.cc
  DEPENDS emtrust_igtl emtrust::OpenIGTLink)

emtrust_add_test(emtrust_igtl_network_test
  SOURCES ServerClientTest.cc
  DEPENDS emtrust_igtl)
