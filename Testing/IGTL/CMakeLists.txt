add_subdirectory(Devices)

# igtl::ImageMessage's own packing: the reference of the IMAGE codec's test and benchmark.
emtrust_add_library(emtrust_igtl_library_image
  SOURCES LibraryImage.cc
  DEPENDS emtrust_igtl emtrust::OpenIGTLink)
target_include_directories(emtrust_igtl_library_image PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")

emtrust_add_test(emtrust_igtl_codec_test
  SOURCES CodecTest.cc Crc64Test.cc ImageWireTest.cc Version2CodecTest.cc
  DEPENDS emtrust_igtl emtrust_igtl_library_image emtrust_igtl_wire emtrust::OpenIGTLink)

emtrust_add_test(emtrust_igtl_network_test
  SOURCES ServerClientTest.cc ServerReceiveTest.cc
  DEPENDS emtrust_igtl emtrust_igtl_wire)

# The real peer: OpenIGTLink's own example client, built from the Debian package's source where
# it is installed (never copied into this repository; a gzipped copy is unpacked into the build
# tree). Without it the test skips and says why.
set(EMTRUST_IGTL_EXAMPLE_DIR /usr/share/doc/openigtlink-examples/examples/Receiver)
set(receiveClientSource "")
if(EXISTS "${EMTRUST_IGTL_EXAMPLE_DIR}/ReceiveClient.cxx")
  set(receiveClientSource "${EMTRUST_IGTL_EXAMPLE_DIR}/ReceiveClient.cxx")
elseif(EXISTS "${EMTRUST_IGTL_EXAMPLE_DIR}/ReceiveClient.cxx.gz")
  set(receiveClientSource "${CMAKE_CURRENT_BINARY_DIR}/ReceiveClient.cxx")
  execute_process(COMMAND gzip -dc "${EMTRUST_IGTL_EXAMPLE_DIR}/ReceiveClient.cxx.gz"
                  OUTPUT_FILE "${receiveClientSource}")
endif()

emtrust_add_test(emtrust_igtl_real_peer_test
  SOURCES RealPeerTest.cc
  DEPENDS emtrust_igtl emtrust_sequence emtrust_devices_testdata)
# It also runs `emtrust devices` against the example client.
target_compile_definitions(emtrust_igtl_real_peer_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_igtl_real_peer_test emtrust)
if(receiveClientSource)
  add_executable(emtrust_igtl_receive_client "${receiveClientSource}")
  # Not our code: its warnings are not ours to fix.
  target_compile_options(emtrust_igtl_receive_client PRIVATE -w)
  # OpenIGTLink 1.11's own example (Debian's), built on that library whichever one EMTrust links
  # (SlicerOpenIGTLink's 3.1 as a Slicer extension): a peer of another make, as users meet.
  find_library(EMTRUST_DEBIAN_OPENIGTLINK_LIBRARY OpenIGTLink PATHS /usr/lib NO_DEFAULT_PATH
               REQUIRED)
  target_include_directories(emtrust_igtl_receive_client BEFORE PRIVATE /usr/include/openigtlink)
  target_link_libraries(emtrust_igtl_receive_client PRIVATE "${EMTRUST_DEBIAN_OPENIGTLINK_LIBRARY}"
                                                            Threads::Threads)
  add_dependencies(emtrust_igtl_real_peer_test emtrust_igtl_receive_client)
  target_compile_definitions(emtrust_igtl_real_peer_test
    PRIVATE EMTRUST_RECEIVE_CLIENT="$<TARGET_FILE:emtrust_igtl_receive_client>")
else()
  target_compile_definitions(emtrust_igtl_real_peer_test PRIVATE EMTRUST_RECEIVE_CLIENT="")
endif()

# PLUS's remote control: commands built by hand from PLUS's command descriptions and the
# protocol, parsed, dispatched and answered over loopback.
emtrust_add_test(emtrust_igtl_remote_test
  SOURCES RemoteCommandTest.cc CommandServiceTest.cc
  DEPENDS emtrust_remote emtrust_igtl_wire tinyxml2::tinyxml2)
