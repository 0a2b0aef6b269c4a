# Logic/MRML against Slicer's real MRML classes (Slicer v5.2.2's MRML core from ../shared/slicer):
# the scene writer, the input that observes OpenIGTLinkIF's nodes, the parameter node, the
# module's core (a session on the nodes or on its own client, the models).
emtrust_add_test(emtrust_mrml_test
  SOURCES
    MrmlModuleCoreTest.cc
    MrmlNodeInputTest.cc
    MrmlParametersTest.cc
    MrmlSceneWriterTest.cc
    OpenIgtLinkIfNodes.cc
  DEPENDS emtrust_mrml emtrust_host emtrust_online_rig ITKFactoryRegistration)
