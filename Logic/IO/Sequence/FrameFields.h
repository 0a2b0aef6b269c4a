#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "IO/Sequence/Sequence.h"
#include "IO/Sequence/SequenceFormat.h"
#include "IO/Sequence/SequenceHeader.h"

// The per-frame fields "Seq_FrameNNNN_<Name>", the same in MetaIO and NRRD but for the
// separator and the name of the image status.
namespace emtrust::sequence_internal {

// The frames that a header's frame fields describe: frames 0..frameCount-1, none missing, each
// with a Timestamp. Throws InputError naming the file, the line or frame, and the field.
//
// A transform without a status field is taken as OK (PLUS writes matrices without status for
// tools it does not track, e.g. a fixed reference). A transform whose status is valid (OK, or a
// switch state, see IsValid) must have a finite matrix; one whose status is not valid keeps
// whatever numbers were written, NaN included, because PLUS writes INVALID poses with stale
// or undefined matrices and users of a recording need the status, not the numbers.
std::vector<SequenceFrame> BuildFrames(const SequenceHeader& header, std::string_view source);

// Throws std::invalid_argument, naming frame `index` and the field, when `frame` cannot be
// written in `format` so that BuildFrames reads it back unchanged.
void CheckWritableFrame(const SequenceFrame& frame, std::size_t index, SequenceFormat format);

// Appends frame `index`'s field lines, "Seq_Frame0012_<name> = <value>\n" (NRRD: ":="), as PLUS
// writes them: names sorted as PLUS's std::map keeps them, then the image status.
void AppendFrameFields(std::string* out, const SequenceFrame& frame, std::size_t index,
                       SequenceFormat format);

}  // namespace emtrust::sequence_internal
