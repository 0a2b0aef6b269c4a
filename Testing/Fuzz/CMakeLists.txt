# The sequence file and OpenIGTLink message fuzzers (libFuzzer + ASan + UBSan) need clang; the main build may use g++,
# so the fuzzer is a small external project compiled with clang, run as the CTest test
# emtrust_sequence_fuzz. Without clang and libFuzzer the test is left out, saying so.
find_program(EMTRUST_FUZZ_CXX NAMES clang++ clang++-14 DOC "clang++ for the libFuzzer target")

if(EMTRUST_FUZZ_CXX AND NOT DEFINED EMTRUST_FUZZ_CXX_WORKS)
  set(probe "${CMAKE_CURRENT_BINARY_DIR}/probe")
  file(WRITE "${probe}.cc"
       "#include <cstddef>\n#include <cstdint>\n"
       "extern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND "${EMTRUST_FUZZ_CXX}" -fsanitize=fuzzer,address,undefined "${probe}.cc"
                          -o "${probe}"
                  RESULT_VARIABLE probeResult OUTPUT_QUIET ERROR_QUIET)
  if(probeResult EQUAL 0)
    set(EMTRUST_FUZZ_CXX_WORKS ON CACHE INTERNAL "clang++ links libFuzzer with ASan and UBSan")
  else()
    set(EMTRUST_FUZZ_CXX_WORKS OFF CACHE INTERNAL "clang++ links libFuzzer with ASan and UBSan")
  endif()
endif()

if(NOT EMTRUST_FUZZ_CXX_WORKS)
  message(STATUS "Sequence fuzz test left out: no clang++ with libFuzzer (Debian: clang, "
                 "libclang-rt-14-dev)")
  return()
endif()

# The reader's sources as the library target lists them, and the two Core files it uses.
get_target_property(sequenceSources emtrust_sequence SOURCES)
get_target_property(sequenceDir emtrust_sequence SOURCE_DIR)
list(TRANSFORM sequenceSources PREPEND "${sequenceDir}/")
set(fuzzSources ${sequenceSources} "${PROJECT_SOURCE_DIR}/Logic/Core/Geometry/InputError.cc"
                "${PROJECT_SOURCE_DIR}/Logic/Core/Tracking/TransformStatus.cc")

set(fuzzBinaryDir "${CMAKE_CURRENT_BINARY_DIR}/clang")
include(ExternalProject)
ExternalProject_Add(emtrust_sequence_fuzzer
  SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/ClangProject"
  BINARY_DIR "${fuzzBinaryDir}"
  CMAKE_CACHE_ARGS
    "-DCMAKE_CXX_COMPILER:FILEPATH=${EMTRUST_FUZZ_CXX}"
    "-DEigen3_DIR:PATH=${Eigen3_DIR}"
    "-DEMTRUST_SOURCE_DIR:PATH=${PROJECT_SOURCE_DIR}"
    "-DEMTRUST_FUZZ_SOURCES:STRING=${fuzzSources}"
  # Two jobs at most: the machines this builds on are small and shared.
  BUILD_COMMAND "${CMAKE_COMMAND}" --build "${fuzzBinaryDir}" --parallel 2
  # The external build cannot see edits of the sources; its own build step is quick when
  # nothing changed.
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS "${fuzzBinaryDir}/SequenceFileFuzzer" "${fuzzBinaryDir}/SequenceSeedCorpus")

add_test(NAME emtrust_sequence_fuzz
         COMMAND "${CMAKE_COMMAND}" "-DFUZZER=${fuzzBinaryDir}/SequenceFileFuzzer"
                 "-DSEEDER=${fuzzBinaryDir}/SequenceSeedCorpus"
                 "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/run" -DRUNS=20000 -DMAX_SECONDS=120
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake")
set_tests_properties(emtrust_sequence_fuzz PROPERTIES TIMEOUT 300 LABELS fuzz)

# The OpenIGTLink message fuzzer (MessageCodec Decode and MessageFramer, the EMTrustStatus
# JSON that `emtrust report` reads from STRING messages, and PLUS's remote-control commands that
# servers parse from STRING and COMMAND messages), the same way: the codec's sources and
# the Core files they use, rebuilt with clang and the sanitizers.
get_target_property(igtlSources emtrust_igtl SOURCES)
get_target_property(igtlDir emtrust_igtl SOURCE_DIR)
list(FILTER igtlSources EXCLUDE REGEX "^(IgtlClient|IgtlServer|Socket)\\.cc$")
list(TRANSFORM igtlSources PREPEND "${igtlDir}/")
set(igtlFuzzSources ${igtlSources} "${PROJECT_SOURCE_DIR}/Logic/Core/Geometry/InputError.cc"
                    "${PROJECT_SOURCE_DIR}/Logic/Core/Geometry/RigidTransform.cc"
                    "${PROJECT_SOURCE_DIR}/Logic/Core/Geometry/TransformName.cc"
                    "${PROJECT_SOURCE_DIR}/Logic/Report/TrustStatus.cc"
                    "${PROJECT_SOURCE_DIR}/Logic/IGTL/Remote/RemoteCommand.cc")
get_target_property(igtlIncludeDirs emtrust::OpenIGTLink INTERFACE_INCLUDE_DIRECTORIES)
set(igtlFuzzBinaryDir "${CMAKE_CURRENT_BINARY_DIR}/igtl-clang")
ExternalProject_Add(emtrust_igtl_fuzzer
  SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/IgtlClangProject"
  BINARY_DIR "${igtlFuzzBinaryDir}"
  CMAKE_CACHE_ARGS
    "-DCMAKE_CXX_COMPILER:FILEPATH=${EMTRUST_FUZZ_CXX}"
    "-DEigen3_DIR:PATH=${Eigen3_DIR}"
    "-DEMTRUST_SOURCE_DIR:PATH=${PROJECT_SOURCE_DIR}"
    "-DEMTRUST_FUZZ_SOURCES:STRING=${igtlFuzzSources}"
    "-DEMTRUST_IGTL_INCLUDE_DIRS:STRING=${igtlIncludeDirs}"
    "-DEMTRUST_IGTL_LIBRARY:STRING=${EMTRUST_OPENIGTLINK_LIBRARIES}"
  BUILD_COMMAND "${CMAKE_COMMAND}" --build "${igtlFuzzBinaryDir}" --parallel 2
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  BUILD_BYPRODUCTS "${igtlFuzzBinaryDir}/IgtlMessageFuzzer" "${igtlFuzzBinaryDir}/IgtlSeedCorpus")

add_test(NAME emtrust_igtl_fuzz
         COMMAND "${CMAKE_COMMAND}" "-DFUZZER=${igtlFuzzBinaryDir}/IgtlMessageFuzzer"
                 "-DSEEDER=${igtlFuzzBinaryDir}/IgtlSeedCorpus"
                 "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/igtl-run" -DRUNS=50000 -DMAX_SECONDS=120
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/RunFuzzer.cmake")
set_tests_properties(emtrust_igtl_fuzz PROPERTIES TIMEOUT 300 LABELS fuzz)
