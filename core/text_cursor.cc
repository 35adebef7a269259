#include "core/text_cursor.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <system_error>

#include "absl/strings/str_cat.h"
#include "absl/strings/string_view.h"
#include "core/status_macros.h"
#include "fast_float/fast_float.h"

namespace ridgeline {
namespace {

bool IsSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// At most this many characters of a bad token are quoted.
constexpr size_t kQuoteMax = 24;

}  // namespace

TextCursor::TextCursor(absl::string_view name, absl::string_view text,
                       char comment)
    : name_(name),
      text_begin_(text.data()),
      text_end_(text.data() + text.size()),
      next_line_(text.data()),
      pos_(text.data()),
      end_(text.data()),
      comment_(comment) {}

bool TextCursor::NextLine() {
  while (next_line_ < text_end_) {
    const char* begin = next_line_;
    const auto* newline = static_cast<const char*>(
        std::memchr(begin, '\n', static_cast<size_t>(text_end_ - begin)));
    const char* end = newline != nullptr ? newline : text_end_;
    next_line_ = newline != nullptr ? newline + 1 : text_end_;
    ++line_;
    pos_ = begin;
    end_ = end;
    if (!LineDone()) return true;
  }
  pos_ = end_ = text_end_;
  return false;
}

void TextCursor::StartAt(size_t offset) {
  const char* target =
      text_begin_ +
      std::min(offset, static_cast<size_t>(text_end_ - text_begin_));
  line_ = std::count(text_begin_, target, '\n');
  next_line_ = target;
  pos_ = end_ = target;
}

bool TextCursor::LineDone() {
  while (pos_ < end_ && IsSpace(*pos_)) ++pos_;
  // A comment ends the line where a token would start (found here rather
  // than by a second scan of every line: this is the readers' hot loop).
  if (pos_ < end_ && *pos_ == comment_ && comment_ != '\0') pos_ = end_;
  return pos_ == end_;
}

bool TextCursor::Ends(const char* p) const {
  return p == end_ || IsSpace(*p) || (*p == comment_ && comment_ != '\0');
}

absl::string_view TextCursor::Word() {
  LineDone();
  const char* begin = pos_;
  while (!Ends(pos_)) ++pos_;
  return absl::string_view(begin, static_cast<size_t>(pos_ - begin));
}

void TextCursor::SkipToSpace() {
  while (!Ends(pos_)) ++pos_;
}

absl::Status TextCursor::Double(absl::string_view what, double& value) {
  if (LineDone()) return Error(absl::StrCat("missing ", what));
  const char* begin = pos_;
  if (*begin == '+' && begin + 1 < end_) ++begin;  // fast_float takes no '+'.
  const fast_float::from_chars_result r =
      fast_float::from_chars(begin, end_, value);
  const bool whole = Ends(r.ptr);
  if (r.ec == std::errc::result_out_of_range && whole) {
    return TokenError(absl::StrCat("is not a finite number (", what, ")"));
  }
  if (r.ec != std::errc() || !whole) {
    return TokenError(absl::StrCat("is not a number (", what, ")"));
  }
  if (!std::isfinite(value)) {
    return TokenError(absl::StrCat("is not a finite number (", what, ")"));
  }
  pos_ = r.ptr;
  return absl::OkStatus();
}

absl::Status TextCursor::Point(std::array<double, 3>& p) {
  RIDGELINE_RETURN_IF_ERROR(Double("x coordinate", p[0]));
  RIDGELINE_RETURN_IF_ERROR(Double("y coordinate", p[1]));
  return Double("z coordinate", p[2]);
}

absl::Status TextCursor::Integer(absl::string_view what, int64_t& value) {
  if (LineDone()) return Error(absl::StrCat("missing ", what));
  const char* p = pos_;
  const bool negative = *p == '-';
  if (*p == '-' || *p == '+') ++p;
  const char* digits = p;
  int64_t v = 0;
  while (p < end_ && *p >= '0' && *p <= '9' && p - digits < 18) {
    v = 10 * v + (*p - '0');
    ++p;
  }
  if (p == digits || (!Ends(p) && *p != '/')) {
    return TokenError(
        absl::StrCat("is not an integer of at most 18 digits (", what, ")"));
  }
  value = negative ? -v : v;
  pos_ = p;
  return absl::OkStatus();
}

absl::Status TextCursor::Error(absl::string_view problem) const {
  return absl::InvalidArgumentError(
      absl::StrCat(name_, ":", line_, ": ", problem));
}

absl::Status TextCursor::TokenError(absl::string_view problem) {
  LineDone();
  const char* end = pos_;
  while (end < end_ && !IsSpace(*end) &&
         static_cast<size_t>(end - pos_) < kQuoteMax)
    ++end;
  return Error(absl::StrCat(
      "'", absl::string_view(pos_, static_cast<size_t>(end - pos_)), "' ",
      problem));
}

absl::Status RejectBinary(absl::string_view name, absl::string_view text,
                          absl::string_view format) {
  const void* nul = std::memchr(text.data(), '\0', text.size());
  if (nul == nullptr) return absl::OkStatus();
  const size_t offset =
      static_cast<size_t>(static_cast<const char*>(nul) - text.data());
  return absl::InvalidArgumentError(absl::StrCat(
      name, ": byte ", offset, " is a NUL byte: binary data, not a text ",
      format, " file"));
}

}  // namespace ridgeline
