// libFuzzer target for the sequence file reader: the input bytes are a sequence file (MetaIO or
// NRRD, told apart by content). Rejecting them with InputError is fine; anything else that
// escapes, a crash or a sanitizer report is a bug. What the reader accepts must also write and
// read back the same, which keeps reader and writer agreeing on what a valid file is, and the
// frame-by-frame reader must agree with the whole-file one: the same pixels of every frame for
// what it accepts, an error somewhere for what it refuses.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "Core/Geometry/InputError.h"
#include "IO/Sequence/SequenceReader.h"
#include "IO/Sequence/SequenceStream.h"
#include "IO/Sequence/SequenceWriter.h"

namespace {

bool SameBits(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0;
}

bool SameFrames(const emtrust::Sequence& a, const emtrust::Sequence& b) {
  if (a.frameCount() != b.frameCount() || a.pixels() != b.pixels()) return false;
  for (std::size_t i = 0; i < a.frameCount(); ++i) {
    const emtrust::SequenceFrame& x = a.frame(i);
    const emtrust::SequenceFrame& y = b.frame(i);
    if (!SameBits(x.timestamp_s, y.timestamp_s) || x.frameNumber != y.frameNumber ||
        x.unfilteredTimestamp_s.has_value() != y.unfilteredTimestamp_s.has_value() ||
        (x.unfilteredTimestamp_s &&
         !SameBits(*x.unfilteredTimestamp_s, *y.unfilteredTimestamp_s)) ||
        x.imageStatus != y.imageStatus || x.transforms.size() != y.transforms.size() ||
        x.fields.size() != y.fields.size()) {
      return false;
    }
    for (const emtrust::SequenceField& field : x.fields) {
      const std::string* value = emtrust::FindField(y.fields, field.name);
      if (value == nullptr || *value != field.value) return false;
    }
    // By name: the writer puts transforms in PLUS's order, sorted by field name.
    for (const emtrust::SequenceTransform& transform : x.transforms) {
      const emtrust::SequenceTransform* other = emtrust::FindTransform(y, transform.name);
      if (other == nullptr || other->status != transform.status) return false;
      for (int k = 0; k < 16; ++k) {
        if (!SameBits(transform.matrix(k / 4, k % 4), other->matrix(k / 4, k % 4))) return false;
      }
    }
  }
  return true;
}

}  // namespace

// Whether the frame-by-frame reader gives what the whole-file reader gives: every frame when it
// accepted the input (`whole`), else an InputError at some frame or at the start.
bool StreamAgrees(std::string_view bytes, const emtrust::DataFileLoader& loadDataFile,
                  const emtrust::Sequence* whole) {
  try {
    emtrust::SequenceStream stream =
        emtrust::SequenceStream::FromBytes(std::string(bytes), "fuzz input", loadDataFile);
    if (whole != nullptr && stream.frameCount() != whole->frameCount()) return false;
    const std::size_t frameBytes = stream.geometry().FrameBytes();
    for (std::size_t k = 0; frameBytes > 0 && k < stream.frameCount(); ++k) {
      const std::uint8_t* pixels = stream.FramePixels(k);
      if (whole != nullptr && std::memcmp(pixels, whole->FramePixels(k), frameBytes) != 0) {
        return false;
      }
    }
  } catch (const emtrust::InputError&) {
    return whole == nullptr;
  }
  return whole != nullptr;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  // A detached data file gets the input itself, so that those paths are fuzzed too.
  const auto loadDataFile = [&](const std::string&) { return std::string(bytes); };
  emtrust::Sequence sequence;
  try {
    sequence = emtrust::ParseSequence(bytes, "fuzz input", loadDataFile);
  } catch (const emtrust::InputError&) {
    if (!StreamAgrees(bytes, loadDataFile, nullptr)) std::abort();
    return 0;
  }
  if (!StreamAgrees(bytes, loadDataFile, &sequence)) std::abort();
  const emtrust::SequenceFormat format = emtrust::DetectFormat(bytes);
  for (const bool compress : {false, true}) {
    const std::string written = emtrust::FormatSequence(sequence, format, {compress});
    if (!SameFrames(sequence, emtrust::ParseSequence(written, "rewritten"))) std::abort();
  }
  return 0;
}
