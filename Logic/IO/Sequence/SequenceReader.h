#pragma once

#include <functional>
#include <string>
#include <string_view>

#include "IO/Sequence/Sequence.h"

namespace emtrust {

// Reads a PLUS sequence file, .igs.mha (MetaIO) or .igs.nrrd (NRRD), told apart by content:
// pixel data after the header or in a separate file beside it (ElementDataFile, data file),
// raw or zlib/gzip-compressed; tracker-only files (DimSize = 0 0 N) included. Throws
// InputError, naming the file, the line or field and what was expected, for any malformed or
// truncated input; see README.md in this folder for what is accepted and why.
Sequence ReadSequence(const std::string& path);

// The bytes of the separate data file `name` that a header refers to; throws InputError when it
// cannot be had.
using DataFileLoader = std::function<std::string(const std::string& name)>;

// ReadSequence for a file held in memory (tests, the fuzzer, data from elsewhere); `sourceName`
// names it in messages. A separate data file is asked of `loadDataFile`; without one, a header
// that names a data file is refused.
Sequence ParseSequence(std::string_view bytes, std::string_view sourceName,
                       const DataFileLoader& loadDataFile = {});

}  // namespace emtrust
