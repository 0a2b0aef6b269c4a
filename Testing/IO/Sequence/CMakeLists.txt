emtrust_add_test(emtrust_sequence_test
  SOURCES
    CorruptSequenceTest.cc
    PlusDataSequenceTest.cc
    SequenceAppenderTest.cc
    SequenceReaderTest.cc
    SequenceTest.cc
    SequenceTestSupport.cc
    SequenceWriterTest.cc
  DEPENDS emtrust_sequence)
