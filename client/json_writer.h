#ifndef RIDGELINE_CLIENT_JSON_WRITER_H_
#define RIDGELINE_CLIENT_JSON_WRITER_H_

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "absl/strings/string_view.h"

namespace ridgeline {

// Writes JSON text incrementally, with commas and indentation handled. Output
// is deterministic: doubles use the shortest of %.15g/%.16g/%.17g that reads
// back to the same bits (so they round-trip), non-finite doubles become null,
// strings are escaped per RFC 8259 (bytes >= 0x80 pass through: callers give
// UTF-8). Misuse (a value where a key is due) is the caller's bug; the writer
// does not check nesting beyond what it needs.
class JsonWriter {
 public:
  // `indent` spaces per level; 0 writes everything on one line. Arrays of
  // scalars are always kept on one line.
  explicit JsonWriter(int indent = 2) : indent_(indent) {}

  void BeginObject();
  void EndObject();
  void BeginArray();
  void EndArray();
  void Key(absl::string_view key);
  void String(absl::string_view value);
  void Int(int64_t value);
  void Double(double value);
  void Bool(bool value);
  void Null();
  // The value, or null when `value` is empty.
  template <typename T>
  void IntOrNull(const std::optional<T>& value) {
    value ? Int(*value) : Null();
  }
  void DoubleOrNull(const std::optional<double>& value) {
    value ? Double(*value) : Null();
  }

  const std::string& text() const { return out_; }

 private:
  struct Level {
    bool is_object;
    bool empty = true;
    bool compact;  // An array holding only scalars so far, on one line.
  };
  void BeforeValue(bool scalar);
  void NewLine(size_t depth);

  int indent_;
  std::string out_;
  std::vector<Level> stack_;
  bool after_key_ = false;
};

// `s` as a quoted, escaped JSON string.
std::string JsonQuote(absl::string_view s);

// The shortest decimal text that parses back to exactly `value`.
std::string JsonNumber(double value);

}  // namespace ridgeline

#endif  // RIDGELINE_CLIENT_JSON_WRITER_H_
