emtrust_add_test(emtrust_igtl_codec_test
  SOURCES CodecTest.cc
  DEPENDS emtrust_igtl emtrust::OpenIGTLink)
