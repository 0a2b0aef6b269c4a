#pragma once

#include <cstddef>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "IO/Sequence/PixelPayload.h"
#include "IO/Sequence/SequenceHeader.h"

// Opening a sequence file and reading its header, shared by the whole-file reader
// (ReadSequence) and the frame-by-frame one (SequenceStream).
namespace emtrust::sequence_internal {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePointer = std::unique_ptr<std::FILE, FileCloser>;

// Throws InputError naming `path` when it cannot be opened.
FilePointer OpenForReading(const std::string& path);
// The data file a header names; a failure names the header, where the name was found.
FilePointer OpenDataFile(const std::string& headerPath, const std::string& dataPath);
// A data file named in a header lies beside it unless the name is absolute.
std::string DataFilePath(const std::string& headerPath, const std::string& dataFile);

[[noreturn]] void ThrowUnterminated(std::string_view source);

SequenceHeader ParseHeader(std::string_view text, SequenceFormat format, std::string_view source);

// What the header says the pixel data must be; `source` names the file that holds them.
PayloadLayout LayoutOf(const SequenceHeader& header, std::string_view source);

// Reads `file` from its start in pieces until the whole header is in `*buffer`, which then
// also holds the bytes read past it; returns the header's size. Throws InputError for a file
// that ends before its header does.
std::size_t ReadHeader(std::FILE* file, const std::string& path, std::string* buffer,
                       SequenceFormat* format);

}  // namespace emtrust::sequence_internal
