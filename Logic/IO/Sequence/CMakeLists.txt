# emtrust_sequence: PLUS sequence files (.igs.mha, .igs.nrrd). Its own strict text-header parser
# and zlib, not ITK's MetaImageIO/NrrdImageIO: see README.md for what ITK did with truncated and
# tracker-only files.
find_package(ZLIB REQUIRED)

emtrust_add_library(emtrust_sequence
  SOURCES
    AtomicFile.cc
    FrameFields.cc
    HeaderText.cc
    ImageGeometry.cc
    MetaHeader.cc
    NrrdHeader.cc
    PixelPayload.cc
    Sequence.cc
    SequenceAppender.cc
    SequenceFile.cc
    SequenceFormat.cc
    SequenceHeader.cc
    SequenceReader.cc
    SequenceStream.cc
    SequenceWriter.cc
  DEPENDS emtrust_tracking Eigen3::Eigen
  PRIVATE_DEPENDS ZLIB::ZLIB)
