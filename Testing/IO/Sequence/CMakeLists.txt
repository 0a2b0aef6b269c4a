emtrust_add_test(emtrust_sequence_test
  SOURCES
    CorruptSequenceTest.cc
    ImageGeometryTest.cc
    PlusDataSequenceTest.cc
    SequenceAppenderTest.cc
    SequenceReaderTest.cc
    SequenceStreamTest.cc
    SequenceTest.cc
    SequenceTestSupport.cc
    SequenceWriterTest.cc
  DEPENDS emtrust_sequence)

# ITK's MetaIO and NRRD readers, as 3D Slicer uses them, on files we write: a real peer. ITK
# only here; its headers stay out of every library.
find_package(ITK REQUIRED COMPONENTS ITKCommon ITKIOImageBase ITKIOMeta ITKIONRRD)
emtrust_add_test(emtrust_sequence_itk_test
  SOURCES
    ItkReadsOurFilesTest.cc
    SequenceTestSupport.cc
  DEPENDS emtrust_sequence ${ITK_LIBRARIES})
target_include_directories(emtrust_sequence_itk_test SYSTEM PRIVATE ${ITK_INCLUDE_DIRS})
