#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "IO/Sequence/SequenceFormat.h"

// Text handling shared by the MetaIO and NRRD header parsers and writers: strict, locale-free
// and allocation-light, because a header can hold 50 000 lines and comes from outside.
namespace emtrust::sequence_internal {

// Without leading and trailing spaces, tabs and carriage returns ("\r\n" line ends).
std::string_view Trim(std::string_view text);

bool StartsWith(std::string_view text, std::string_view prefix);
bool EndsWith(std::string_view text, std::string_view suffix);
bool EqualsIgnoringCase(std::string_view a, std::string_view b);

// Splits at runs of spaces and tabs; `words` is cleared first.
void SplitWords(std::string_view text, std::vector<std::string_view>* words);

// Whole-text parsers: false unless all of `text` is one number. Doubles accept a leading '+'
// and also "nan" and "inf" (callers decide whether those are allowed).
bool ParseDouble(std::string_view text, double* value);
bool ParseCount(std::string_view text, std::uint64_t* value);  // non-negative decimal integer
bool ParseInteger(std::string_view text, std::int64_t* value);

// Parses exactly `count` whitespace-separated numbers into `values`. On failure returns false
// and sets `*problem` to what was found instead, e.g. "15 numbers" or "'abc' as number 3".
bool ParseNumbers(std::string_view text, std::size_t count, double* values, std::string* problem);

// The shortest decimal text that reads back as exactly `value` (std::to_chars), so a written
// matrix or timestamp round-trips bit for bit.
void AppendDouble(std::string* out, double value);
void AppendNumbers(std::string* out, const double* values, std::size_t count);

// Text for an error message: at most 60 characters, control bytes shown as '?', so that a
// message about binary garbage stays one short readable line. Quoted() adds single quotes.
std::string Printable(std::string_view text);
std::string Quoted(std::string_view text);

// Throws InputError "<source>: line <n>: <key>: expected <expected>, got <got>".
[[noreturn]] void ThrowAtLine(std::string_view source, std::size_t line, std::string_view key,
                              std::string_view expected, std::string_view got);

// Iterates over lines, without their "\n"; counts them from 1.
class LineCursor {
 public:
  explicit LineCursor(std::string_view text) : text_(text) {}
  bool Next(std::string_view* line);
  std::size_t lineNumber() const { return lineNumber_; }

 private:
  std::string_view text_;
  std::size_t offset_ = 0;
  std::size_t lineNumber_ = 0;
};

// Finds where a header ends in a buffer that may still be growing: just past MetaIO's
// "ElementDataFile = ..." line, or past NRRD's blank line. `*scanned` (0 at first) keeps how
// far whole lines were examined, so each byte is looked at once however the data arrives.
// With `atEnd` (no more bytes will come) an unterminated last line counts, and an NRRD header
// without a blank line ends at the end (its data is in a separate file).
std::optional<std::size_t> FindHeaderEnd(std::string_view bytes, SequenceFormat format,
                                         std::size_t* scanned, bool atEnd);

}  // namespace emtrust::sequence_internal
