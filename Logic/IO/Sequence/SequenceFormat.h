#pragma once

#include <string>
#include <string_view>

namespace emtrust {

// The two PLUS sequence file formats: MetaIO (.igs.mha, .mha, .mhd) and NRRD (.igs.nrrd, .nrrd,
// .nhdr).
enum class SequenceFormat { kMetaImage, kNrrd };

// From a file name's extension; throws std::invalid_argument for any other extension.
SequenceFormat FormatFromPath(std::string_view path);

// From a file's first bytes: NRRD files start with their magic "NRRD000", MetaIO ones with
// a field. The reader looks at content, not names, so a misnamed file still reads.
SequenceFormat DetectFormat(std::string_view firstBytes);

// The tracked image recording that goes with a tracking recording, as `emtrust simulate` writes
// it and `emtrust detect` looks for it: "REC.igs.mha" → "REC_<suffix>.igs.mha" (also for .mha,
// .igs.nrrd, .nrrd).
std::string CompanionPath(const std::string& trackingPath, const std::string& suffix);

}  // namespace emtrust
