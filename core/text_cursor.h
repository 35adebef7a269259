#ifndef RIDGELINE_CORE_TEXT_CURSOR_H_
#define RIDGELINE_CORE_TEXT_CURSOR_H_

#include <array>
#include <cstdint>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace ridgeline {

// Walks a text mesh file (OBJ, OFF, ASCII PLY, ASCII STL) line by line and
// parses the numbers on each line, so that every reader reports problems the
// same way: "NAME:LINE: problem", quoting the offending token.
//
// Numbers are parsed by fast_float (correctly rounded to double, as strtod,
// without locale or allocation); NaN, Inf and anything that is not a whole
// token of digits are errors. Lines end at '\n' ("\r\n" too); with a
// comment character set, a line also ends where a token would start with
// it, and a token ends before it ("1.5#c" is 1.5).
// Cost: O(line length) per call, no allocation.
class TextCursor {
 public:
  // `text` must outlive the cursor. comment = '\0' for formats without
  // comments.
  TextCursor(absl::string_view name, absl::string_view text, char comment);

  // Advances to the next line that holds anything but spaces (blank and
  // comment-only lines are skipped). False at the end of the text.
  bool NextLine();
  // Makes the line that starts at byte `offset` the current one (used when a
  // reader's header ends in the middle of the text).
  void StartAt(size_t offset);

  // Byte offset of the line after the current one.
  size_t NextLineOffset() const {
    return static_cast<size_t>(next_line_ - text_begin_);
  }
  // The current line's 1-based number; 0 before the first NextLine.
  int64_t line() const { return line_; }
  // Spaces and tabs skipped, true when nothing is left on the line.
  bool LineDone();
  // The next whitespace-separated token on the line (empty at its end).
  absl::string_view Word();
  // The next token as a finite double; `what` names it in the error.
  absl::Status Double(absl::string_view what, double& value);
  // The next three tokens as the x, y and z coordinates of a point.
  absl::Status Point(std::array<double, 3>& p);
  // The next token as a signed decimal integer of at most 18 digits. A token
  // like OBJ's "12/4/7" ends at the first '/', leaving the rest
  // (SkipToSpace skips it).
  absl::Status Integer(absl::string_view what, int64_t& value);
  // Skips to the next space or tab on the line.
  void SkipToSpace();

  // True at the end of the line, a space or a comment character.
  bool Ends(const char* p) const;

  // InvalidArgument "NAME:LINE: problem".
  absl::Status Error(absl::string_view problem) const;
  // The same for the next token, quoted: "NAME:LINE: 'tok' problem".
  absl::Status TokenError(absl::string_view problem);

 private:
  absl::string_view name_;
  const char* text_begin_;
  const char* text_end_;
  const char* next_line_;  // Start of the line after the current one.
  const char* pos_;        // In the current line.
  const char* end_;        // End of the current line's content.
  int64_t line_ = 0;
  char comment_;
};

// InvalidArgument when `text` holds a NUL byte (a binary file behind a text
// extension), naming the byte offset. Cost: one memchr over the text.
absl::Status RejectBinary(absl::string_view name, absl::string_view text,
                          absl::string_view format);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_TEXT_CURSOR_H_
