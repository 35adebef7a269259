#include "client/json_writer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "absl/strings/str_cat.h"

namespace ridgeline {

std::string JsonQuote(absl::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    const unsigned char u = static_cast<unsigned char>(c);
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\b':
        out += "\\b";
        break;
      case '\f':
        out += "\\f";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (u < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof(buf), "\\u%04x", u);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  out += '"';
  return out;
}

std::string JsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  if (value == 0) return std::signbit(value) ? "-0" : "0";
  char buf[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof(buf), "%.*g", precision, value);
    if (std::strtod(buf, nullptr) == value) break;
  }
  return buf;
}

void JsonWriter::NewLine(size_t depth) {
  if (indent_ == 0) return;
  out_ += '\n';
  out_.append(depth * indent_, ' ');
}

void JsonWriter::BeforeValue(bool scalar) {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (stack_.empty()) return;
  Level& level = stack_.back();
  if (!scalar) level.compact = false;
  if (!level.empty) out_ += level.compact ? ", " : ",";
  if (!level.compact) NewLine(stack_.size());
  level.empty = false;
}

void JsonWriter::BeginObject() {
  BeforeValue(false);
  out_ += '{';
  stack_.push_back({true, true, false});
}

void JsonWriter::EndObject() {
  const bool empty = stack_.back().empty;
  stack_.pop_back();
  if (!empty) NewLine(stack_.size());
  out_ += '}';
}

void JsonWriter::BeginArray() {
  BeforeValue(false);
  out_ += '[';
  stack_.push_back({false, true, true});
}

void JsonWriter::EndArray() {
  const Level level = stack_.back();
  stack_.pop_back();
  if (!level.empty && !level.compact) NewLine(stack_.size());
  out_ += ']';
}

void JsonWriter::Key(absl::string_view key) {
  BeforeValue(false);
  out_ += JsonQuote(key);
  out_ += indent_ == 0 ? ":" : ": ";
  after_key_ = true;
}

void JsonWriter::String(absl::string_view value) {
  BeforeValue(true);
  out_ += JsonQuote(value);
}

void JsonWriter::Int(int64_t value) {
  BeforeValue(true);
  absl::StrAppend(&out_, value);
}

void JsonWriter::Double(double value) {
  BeforeValue(true);
  out_ += JsonNumber(value);
}

void JsonWriter::Bool(bool value) {
  BeforeValue(true);
  out_ += value ? "true" : "false";
}

void JsonWriter::Null() {
  BeforeValue(true);
  out_ += "null";
}

}  // namespace ridgeline
