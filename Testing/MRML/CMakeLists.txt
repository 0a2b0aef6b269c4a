# Logic/MRML against Slicer's real MRML classes (Slicer v5.2.2's MRML core from ../shared/slicer):
# the scene writer, the models, the input that observes OpenIGTLinkIF's nodes, the parameter
# node, the module's core (a session on the nodes or on its own client, the models), the scene's
# report.
emtrust_add_test(emtrust_mrml_test
  SOURCES
    MrmlModelsTest.cc
    MrmlModuleCoreTest.cc
    MrmlNodeInputTest.cc
    MrmlParametersTest.cc
    MrmlSceneReportTest.cc
    MrmlSceneWriterTest.cc
    OpenIgtLinkIfNodes.cc
  DEPENDS emtrust_mrml emtrust_host emtrust_online_rig ITKFactoryRegistration)

# Slicer's own sequence reader (vtkMRMLLinearTransformSequenceStorageNode) on what EMTrust writes:
# `simulate`'s and `detect`'s recordings, MessageRecorder's (`run --record`), PLUS's re-written.
emtrust_add_test(emtrust_mrml_sequence_test
  SOURCES
    SlicerSequenceReaderTest.cc
    SlicerSequenceReader.cc
    ../Cli/CommandRun.cc
  DEPENDS emtrust_sequence emtrust_pipeline MRMLCore ITKFactoryRegistration)
# MRML's headers are not ours to keep warning-free.
target_include_directories(emtrust_mrml_sequence_test SYSTEM PRIVATE ${SlicerMRMLCore_INCLUDE_DIRS})
target_compile_definitions(emtrust_mrml_sequence_test PRIVATE
  EMTRUST_EXECUTABLE="$<TARGET_FILE:emtrust>")
add_dependencies(emtrust_mrml_sequence_test emtrust)
