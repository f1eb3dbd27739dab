#include "core/model/JsonReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace tmsarch {
namespace {

using json = nlohmann::json;

// Builds the document like nlohmann's own DOM parser, but keeps what that
// parser throws away: the byte position of a number that overflows a double
// and the JSON pointer of every key that repeats within one object. Iterative
// (an explicit stack), so deeply nested hostile input cannot overflow the
// call stack.
class LocatingBuilder {
 public:
  explicit LocatingBuilder(const std::string& file) : file_(file) {}

  json& root() { return root_; }
  std::vector<Diagnostic>& duplicates() { return duplicates_; }
  std::size_t errorPosition() const { return errorPosition_; }
  const std::string& errorMessage() const { return errorMessage_; }
  bool failed() const { return failed_; }

  bool null() { return insert(json(nullptr)); }
  bool boolean(bool v) { return insert(json(v)); }
  bool number_integer(json::number_integer_t v) { return insert(json(v)); }
  bool number_unsigned(json::number_unsigned_t v) { return insert(json(v)); }
  bool number_float(json::number_float_t v, const json::string_t&) { return insert(json(v)); }
  bool string(json::string_t& v) { return insert(json(std::move(v))); }
  bool binary(json::binary_t& v) { return insert(json(json::binary_t(std::move(v)))); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& k) {
    Frame& top = stack_.back();
    if (top.container->contains(k)) {
      duplicates_.push_back({file_, pointerOfKey(k),
                             "key \"" + JsonReader::printable(k) + "\" appears twice in this object",
                             "keep one of them; a repeated key would silently replace the first value"});
    }
    top.key = std::move(k);
    return true;
  }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) {
    failed_ = true;
    errorPosition_ = position;
    errorMessage_ = ex.what();
    return false;
  }

 private:
  struct Frame {
    json* container;
    std::string key;  // the key whose value is being read, in an object
  };

  json* place(json value) {
    if (stack_.empty()) {
      root_ = std::move(value);
      return &root_;
    }
    Frame& top = stack_.back();
    if (top.container->is_array()) {
      top.container->push_back(std::move(value));
      return &top.container->back();
    }
    json& slot = (*top.container)[top.key];
    slot = std::move(value);
    return &slot;
  }
  bool insert(json value) {
    place(std::move(value));
    return true;
  }
  bool open(json empty) {
    // Elements of an array are not moved while the array's child is open:
    // nothing is appended to the parent until the child closes.
    stack_.push_back({place(std::move(empty)), {}});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }

  std::string pointerOfKey(const std::string& k) const {
    std::string out;
    for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {
      const Frame& f = stack_[i];
      if (f.container->is_array())
        out += "/" + std::to_string(f.container->size() - 1);
      else
        out += "/" + JsonReader::escapePointer(f.key);
    }
    return out + "/" + JsonReader::escapePointer(k);
  }

  const std::string& file_;
  json root_;
  std::vector<Frame> stack_;
  std::vector<Diagnostic> duplicates_;
  bool failed_ = false;
  std::size_t errorPosition_ = 0;
  std::string errorMessage_;
};

// Optimal string alignment distance: insertions, deletions, substitutions
// and swaps of neighbours ("edgse" -> "edges") cost 1 each.
std::size_t editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string quoted(const char* key) {
  return std::string("\"") + key + "\"";
}

}  // namespace

void JsonReader::error(const std::string& pointer, std::string message, std::string fix) {
  diagnostics_.push_back({file_, pointer.empty() ? "/" : pointer, std::move(message), std::move(fix)});
}

void JsonReader::checkKeys(const nlohmann::json& obj, const std::string& pointer,
                           const std::vector<std::string>& known) {
  if (!obj.is_object()) return;
  for (const auto& [key, value] : obj.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string fix;
    if (auto guess = closestMatch(key, known); !guess.empty()) {
      fix = "did you mean \"" + guess + "\"?";
    } else {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      fix = "check the spelling; known keys here: " + list;
    }
    error(pointer + "/" + escapePointer(key), "unknown key \"" + printable(key) + "\"", fix);
  }
}

const nlohmann::json* JsonReader::member(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                         bool required, const char* expected) {
  if (!obj.is_object()) return nullptr;
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (required)
      error(pointer + "/" + escapePointer(key), "missing " + quoted(key), "add " + quoted(key) + ": " + expected);
    return nullptr;
  }
  return &*it;
}

std::optional<std::string> JsonReader::string(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                              bool required) {
  const auto* v = member(obj, pointer, key, required, "a string");
  if (!v) return std::nullopt;
  if (!v->is_string()) {
    error(pointer + "/" + escapePointer(key), quoted(key) + " must be a string, not " + v->type_name(),
          "put the value in double quotes");
    return std::nullopt;
  }
  return v->get<std::string>();
}

std::optional<double> JsonReader::number(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                         bool required, double min, double max) {
  const auto* v = member(obj, pointer, key, required, "a number");
  if (!v) return std::nullopt;
  const std::string p = pointer + "/" + escapePointer(key);
  if (!v->is_number()) {
    std::string hint = "write a plain number such as 1.5 (no quotes, no units)";
    if (v->is_string()) {
      const auto& s = v->get_ref<const std::string&>();
      if (s == "NaN" || s == "nan" || s == "Infinity" || s == "inf" || s == "-Infinity")
        hint = "JSON has no NaN or infinity; write a finite value";
    }
    error(p, quoted(key) + " must be a number, not " + v->type_name(), hint);
    return std::nullopt;
  }
  double d = v->get<double>();
  if (!std::isfinite(d)) {
    error(p, quoted(key) + " is not a finite number", "write a finite value");
    return std::nullopt;
  }
  if (d < min || d > max) {
    std::string fix = "use a value between " + formatNumber(min) + " and " + formatNumber(max);
    error(p, quoted(key) + " = " + formatNumber(d) + (d < 0 && min >= 0 ? " is negative" : " is out of range"), fix);
    return std::nullopt;
  }
  return d;
}

std::optional<std::int64_t> JsonReader::integer(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                                bool required, std::int64_t min, std::int64_t max) {
  const auto* v = member(obj, pointer, key, required, "an integer");
  if (!v) return std::nullopt;
  const std::string p = pointer + "/" + escapePointer(key);
  const std::string range = "use a whole number between " + std::to_string(min) + " and " + std::to_string(max);
  if (!v->is_number_integer()) {
    if (v->is_number_float())
      error(p, quoted(key) + " = " + formatNumber(v->get<double>()) + " is not a whole number", range);
    else
      error(p, quoted(key) + " must be a whole number, not " + v->type_name(), "write an integer such as 3");
    return std::nullopt;
  }
  if (v->is_number_unsigned() && v->get<std::uint64_t>() > static_cast<std::uint64_t>(max)) {
    error(p, quoted(key) + " = " + std::to_string(v->get<std::uint64_t>()) + " is out of range", range);
    return std::nullopt;
  }
  std::int64_t i = v->get<std::int64_t>();
  if (i < min || i > max) {
    error(p, quoted(key) + " = " + std::to_string(i) + " is out of range", range);
    return std::nullopt;
  }
  return i;
}

std::optional<std::uint64_t> JsonReader::unsignedInteger(const nlohmann::json& obj, const std::string& pointer,
                                                         const char* key, bool required) {
  const auto* v = member(obj, pointer, key, required, "a whole number");
  if (!v) return std::nullopt;
  const std::string p = pointer + "/" + escapePointer(key);
  if (v->is_number_unsigned()) return v->get<std::uint64_t>();
  if (v->is_number_integer())
    error(p, quoted(key) + " = " + std::to_string(v->get<std::int64_t>()) + " is negative",
          "use a whole number from 0 to 18446744073709551615");
  else
    error(p,
          quoted(key) + " must be a whole number, not " +
              (v->is_number() ? formatNumber(v->get<double>()) : v->type_name()),
          "use a whole number from 0 to 18446744073709551615");
  return std::nullopt;
}

std::optional<bool> JsonReader::boolean(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                        bool required) {
  const auto* v = member(obj, pointer, key, required, "true or false");
  if (!v) return std::nullopt;
  if (!v->is_boolean()) {
    error(pointer + "/" + escapePointer(key), quoted(key) + " must be true or false, not " + v->type_name(),
          "write true or false without quotes");
    return std::nullopt;
  }
  return v->get<bool>();
}

const nlohmann::json* JsonReader::object(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                         bool required) {
  const auto* v = member(obj, pointer, key, required, "{...}");
  if (!v) return nullptr;
  if (!v->is_object()) {
    error(pointer + "/" + escapePointer(key), quoted(key) + " must be an object, not " + v->type_name(),
          "write it as { ... }");
    return nullptr;
  }
  return v;
}

const nlohmann::json* JsonReader::array(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                        bool required) {
  const auto* v = member(obj, pointer, key, required, "[...]");
  if (!v) return nullptr;
  if (!v->is_array()) {
    error(pointer + "/" + escapePointer(key), quoted(key) + " must be an array, not " + v->type_name(),
          "write it as [ ... ]");
    return nullptr;
  }
  return v;
}

std::string JsonReader::escapePointer(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

std::string JsonReader::formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string JsonReader::printable(std::string_view text, std::size_t maxLength) {
  std::string out;
  for (unsigned char c : text) {
    if (out.size() >= maxLength) {
      out += "...";
      break;
    }
    if (c >= 0x20 && c < 0x7f) {
      out += static_cast<char>(c);
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", c);
      out += buf;
    }
  }
  return out;
}

std::string JsonReader::closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  // Long hostile keys would make the quadratic distance slow; no typo is that long.
  if (word.size() > 64) return {};
  std::string best;
  std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
  for (const auto& c : candidates) {
    std::size_t d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  const std::size_t tolerance = std::max<std::size_t>(1, std::min(word.size(), best.size()) / 3);
  return bestDistance <= tolerance ? best : std::string();
}

Diagnostic JsonReader::parseErrorDiagnostic(std::string_view text, const std::string& file, std::size_t byte,
                                            const std::string& what) {
  // nlohmann reports the byte after the offending character (1-based).
  std::size_t pos = std::min(byte > 0 ? byte - 1 : 0, text.size());
  std::size_t line = 1, col = 1;
  for (std::size_t i = 0; i < pos; ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  std::string detail = what;
  if (auto at = detail.find("syntax error"); at != std::string::npos) detail = detail.substr(at);
  std::string fix = "correct the JSON syntax at that place (a missing comma, quote or bracket is the usual cause)";
  if (detail.find("number overflow") != std::string::npos) {
    if (auto at = detail.find("number overflow"); at != std::string::npos) detail = detail.substr(at);
    fix = "write a number of ordinary size; JSON numbers must fit a double (about 1.8e308)";
  } else if (detail.find("UTF-8") != std::string::npos) {
    fix = "save the file as UTF-8";
  }
  return {file, "line " + std::to_string(line) + ", column " + std::to_string(col),
          "invalid JSON: " + printable(detail, 200), fix};
}

nlohmann::json JsonReader::parseDocument(std::string_view text, const std::string& file) {
  // JSON text never holds a raw NUL (strings escape it as \u0000); one is a
  // binary file or a disk image, which the parser would only call an early
  // end of input.
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    Diagnostic d = parseErrorDiagnostic(text, file, nul + 1, "");
    d.message = "the file holds a NUL byte here: it is binary, not JSON text";
    d.fix = "give the project's .json file (JSON is plain UTF-8 text)";
    throw InputError(d);
  }
  LocatingBuilder builder(file);
  nlohmann::json::sax_parse(text.begin(), text.end(), &builder);
  if (builder.failed())
    throw InputError(parseErrorDiagnostic(text, file, builder.errorPosition(), builder.errorMessage()));
  if (!builder.duplicates().empty()) throw InputError(std::move(builder.duplicates()));
  return std::move(builder.root());
}

}  // namespace tmsarch
