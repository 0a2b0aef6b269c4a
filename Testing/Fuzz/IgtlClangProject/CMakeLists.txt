# Built from Testing/Fuzz/CMakeLists.txt as an external project, always with clang: the
# OpenIGTLink codecs' sources compiled again with libFuzzer, AddressSanitizer and
# UndefinedBehaviorSanitizer (the OpenIGTLink library itself is linked as installed), the fuzz
# target and its seed generator.
cmake_minimum_required(VERSION 3.16)
project(EMTrustIgtlFuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tinyxml2 REQUIRED)  # the remote-control commands' XML (linked as installed)

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)

add_library(emtrust_igtl_sanitized STATIC ${EMTRUST_FUZZ_SOURCES})
target_include_directories(emtrust_igtl_sanitized PUBLIC "${EMTRUST_SOURCE_DIR}/Logic")
target_include_directories(emtrust_igtl_sanitized SYSTEM PUBLIC ${EMTRUST_IGTL_INCLUDE_DIRS})
target_compile_options(emtrust_igtl_sanitized
  PUBLIC ${sanitizers} -fno-omit-frame-pointer -g -O1
  PRIVATE -fsanitize=fuzzer-no-link -Wall -Wextra)
target_link_options(emtrust_igtl_sanitized PUBLIC ${sanitizers})
target_link_libraries(emtrust_igtl_sanitized PUBLIC Eigen3::Eigen tinyxml2::tinyxml2
                                                    ${EMTRUST_IGTL_LIBRARY})

add_executable(IgtlMessageFuzzer ../IgtlMessageFuzzer.cc)
target_compile_options(IgtlMessageFuzzer PRIVATE -fsanitize=fuzzer -Wall -Wextra -Wpedantic)
target_link_options(IgtlMessageFuzzer PRIVATE -fsanitize=fuzzer)
target_link_libraries(IgtlMessageFuzzer PRIVATE emtrust_igtl_sanitized)

add_executable(IgtlSeedCorpus ../IgtlSeedCorpus.cc)
target_compile_options(IgtlSeedCorpus PRIVATE -Wall -Wextra -Wpedantic)
target_link_libraries(IgtlSeedCorpus PRIVATE emtrust_igtl_sanitized)
