# Built from Testing/Fuzz/CMakeLists.txt as an external project, always with clang (the main
# build may use g++): the sequence reader's sources compiled again with libFuzzer,
# AddressSanitizer and UndefinedBehaviorSanitizer, the fuzz target and its seed generator.
cmake_minimum_required(VERSION 3.16)
project(EMTrustSequenceFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)

# Every sanitizer report aborts, so the fuzzer stops on it and the test fails.
set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)

add_library(emtrust_sequence_sanitized STATIC ${EMTRUST_FUZZ_SOURCES})
target_include_directories(emtrust_sequence_sanitized PUBLIC "${EMTRUST_SOURCE_DIR}/Logic")
target_compile_options(emtrust_sequence_sanitized
  PUBLIC ${sanitizers} -fno-omit-frame-pointer -g -O1
  PRIVATE -fsanitize=fuzzer-no-link -Wall -Wextra -Wpedantic)
target_link_options(emtrust_sequence_sanitized PUBLIC ${sanitizers})
target_link_libraries(emtrust_sequence_sanitized PUBLIC Eigen3::Eigen ZLIB::ZLIB)

add_executable(SequenceFileFuzzer ../SequenceFileFuzzer.cc)
target_compile_options(SequenceFileFuzzer PRIVATE -fsanitize=fuzzer -Wall -Wextra -Wpedantic)
target_link_options(SequenceFileFuzzer PRIVATE -fsanitize=fuzzer)
target_link_libraries(SequenceFileFuzzer PRIVATE emtrust_sequence_sanitized)

add_executable(SequenceSeedCorpus ../SequenceSeedCorpus.cc)
target_compile_options(SequenceSeedCorpus PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(SequenceSeedCorpus PRIVATE emtrust_sequence_sanitized)
