# Logic/MRML against Slicer's real MRML classes (Slicer v5.2.2's MRML core from ../shared/slicer):
# the scene writer, the input that observes OpenIGTLinkIF's nodes, a session on them.
emtrust_add_test(emtrust_mrml_test
  SOURCES
    MrmlNodeInputTest.cc
    MrmlParametersTest.cc
    MrmlSceneWriterTest.cc
  DEPENDS emtrust_mrml emtrust_host emtrust_online_rig ITKFactoryRegistration)
