#include "IO/Sequence/SequenceFormat.h"

#include <stdexcept>
#include <string>

#include "IO/Sequence/HeaderText.h"

namespace emtrust {

SequenceFormat FormatFromPath(std::string_view path) {
  using sequence_internal::EndsWith;
  if (EndsWith(path, ".mha") || EndsWith(path, ".mhd")) return SequenceFormat::kMetaImage;
  if (EndsWith(path, ".nrrd") || EndsWith(path, ".nhdr")) return SequenceFormat::kNrrd;
  throw std::invalid_argument(std::string(path) +
                              ": expected a sequence file name ending in .mha or .nrrd");
}

SequenceFormat DetectFormat(std::string_view firstBytes) {
  return sequence_internal::StartsWith(firstBytes, "NRRD000") ? SequenceFormat::kNrrd
                                                              : SequenceFormat::kMetaImage;
}

std::string CompanionPath(const std::string& trackingPath, const std::string& suffix) {
  for (const std::string_view extension : {".igs.mha", ".igs.nrrd", ".mha", ".nrrd"}) {
    if (trackingPath.size() > extension.size() &&
        sequence_internal::EndsWith(trackingPath, extension)) {
      return trackingPath.substr(0, trackingPath.size() - extension.size()) + "_" + suffix +
             ".igs.mha";
    }
  }
  return trackingPath + "_" + suffix + ".igs.mha";
}

}  // namespace emtrust
