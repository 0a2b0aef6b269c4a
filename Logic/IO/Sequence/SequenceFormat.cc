#include "IO/Sequence/SequenceFormat.h"

#include <stdexcept>
#include <string>

namespace emtrust {
namespace {

bool EndsWith(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && text.substr(text.size() - suffix.size()) == suffix;
}

}  // namespace

SequenceFormat FormatFromPath(std::string_view path) {
  if (EndsWith(path, ".mha") || EndsWith(path, ".mhd")) return SequenceFormat::kMetaImage;
  if (EndsWith(path, ".nrrd") || EndsWith(path, ".nhdr")) return SequenceFormat::kNrrd;
  throw std::invalid_argument(std::string(path) +
                              ": expected a sequence file name ending in .mha or .nrrd");
}

SequenceFormat DetectFormat(std::string_view firstBytes) {
  return firstBytes.substr(0, 7) == "NRRD000" ? SequenceFormat::kNrrd : SequenceFormat::kMetaImage;
}

}  // namespace emtrust
