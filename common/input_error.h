#pragma once
// Bad input from a user (a file, a flag, a value): the command prints the
// message, writes nothing and exits with status 2.
//
// A library below the command layer speaks of its options' fields, not of
// flags: InputError::about_fields("{noise_scale} must be positive") reads
// "noise_scale must be positive" (what(), e.g. in a sweep's results, whose
// keys are the fields), and the command layer names each field's flag instead
// ("--noise-scale must be positive", apps/flag_names). Text that is not a
// field (a file name, the user's own spec) goes in through literal(): its
// braces doubled, "{{" and "}}" read as one brace.

#include <stdexcept>
#include <string>

namespace elevsim {

class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
  // `text` names each options field as {field}
  static InputError about_fields(const std::string& text) { return InputError(text, plain(text)); }
  // the text with its {field} marks; empty for a plain message
  const std::string& field_text() const { return field_text_; }
  // `text` (a plain message or one with {field} marks) with its fields written as they are
  static std::string plain(const std::string& text) {
    std::string out;
    for (size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if ((c == '{' || c == '}') && i + 1 < text.size() && text[i + 1] == c)
        out += text[i++];  // "{{", "}}": a brace of the text
      else if (c != '{' && c != '}')
        out += c;
    }
    return out;
  }
  // `text` as it is inside a {field} text (its braces doubled): a file name, the user's spec
  static std::string literal(const std::string& text) {
    std::string out;
    for (char c : text) {
      out += c;
      if (c == '{' || c == '}') out += c;
    }
    return out;
  }

 private:
  InputError(const std::string& field_text, const std::string& what)
      : std::runtime_error(what), field_text_(field_text) {}
  std::string field_text_;
};

// the {field} text of an error: an InputError's own, else its message as a literal
inline std::string field_text_of(const std::exception& e) {
  const auto* ie = dynamic_cast<const InputError*>(&e);
  return ie && !ie->field_text().empty() ? ie->field_text() : InputError::literal(e.what());
}

}  // namespace elevsim
