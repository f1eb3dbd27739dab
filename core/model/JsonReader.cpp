#include "model/JsonReader.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace tmsarch {

void JsonReader::error(const std::string& pointer, std::string message, std::string fix) {
  diagnostics_.push_back({file_, pointer.empty() ? "/" : pointer, std::move(message), std::move(fix)});
}

void JsonReader::checkKeys(const nlohmann::json& obj, const std::string& pointer,
                           const std::vector<std::string>& known) {
  if (!obj.is_object()) return;
  for (const auto& [key, value] : obj.items()) {
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    error(pointer + "/" + escapePointer(key), "unknown key \"" + key + "\"",
          "check the spelling; known keys here: " + list);
  }
}

const nlohmann::json* JsonReader::member(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                         bool required, const char* expected) {
  if (!obj.is_object()) return nullptr;
  auto it = obj.find(key);
  if (it == obj.end()) {
    if (required)
      error(pointer, std::string("missing \"") + key + "\"", std::string("add \"") + key + "\": " + expected);
    return nullptr;
  }
  return &*it;
}

std::optional<std::string> JsonReader::string(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                              bool required) {
  const auto* v = member(obj, pointer, key, required, "a string");
  if (!v) return std::nullopt;
  if (!v->is_string()) {
    error(pointer + "/" + key, std::string("\"") + key + "\" must be a string, not " + v->type_name(),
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
    error(p, std::string("\"") + key + "\" must be a number, not " + v->type_name(),
          "write a plain number such as 1.5 (no quotes, no units)");
    return std::nullopt;
  }
  double d = v->get<double>();
  if (!std::isfinite(d)) {
    error(p, std::string("\"") + key + "\" is not a finite number", "write a finite value");
    return std::nullopt;
  }
  if (d < min || d > max) {
    std::string fix = "use a value between " + formatNumber(min) + " and " + formatNumber(max);
    error(
        p,
        std::string("\"") + key + "\" = " + formatNumber(d) + (d < 0 && min >= 0 ? " is negative" : " is out of range"),
        fix);
    return std::nullopt;
  }
  return d;
}

std::optional<std::int64_t> JsonReader::integer(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                                bool required, std::int64_t min, std::int64_t max) {
  const auto* v = member(obj, pointer, key, required, "an integer");
  if (!v) return std::nullopt;
  const std::string p = pointer + "/" + key;
  if (!v->is_number_integer()) {
    error(p, std::string("\"") + key + "\" must be a whole number, not " + v->type_name(),
          "write an integer such as 3");
    return std::nullopt;
  }
  std::int64_t i = v->is_number_unsigned() && v->get<std::uint64_t>() > std::uint64_t(INT64_MAX)
                       ? INT64_MAX
                       : v->get<std::int64_t>();
  if (i < min || i > max) {
    error(p, std::string("\"") + key + "\" = " + std::to_string(i) + " is out of range",
          "use a value between " + std::to_string(min) + " and " + std::to_string(max));
    return std::nullopt;
  }
  return i;
}

std::optional<bool> JsonReader::boolean(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                        bool required) {
  const auto* v = member(obj, pointer, key, required, "true or false");
  if (!v) return std::nullopt;
  if (!v->is_boolean()) {
    error(pointer + "/" + key, std::string("\"") + key + "\" must be true or false, not " + v->type_name(),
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
    error(pointer + "/" + key, std::string("\"") + key + "\" must be an object, not " + v->type_name(),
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
    error(pointer + "/" + key, std::string("\"") + key + "\" must be an array, not " + v->type_name(),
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
  return {file, "line " + std::to_string(line) + ", column " + std::to_string(col), "invalid JSON: " + detail,
          "correct the JSON syntax at that place (a missing comma, quote or bracket is the usual cause)"};
}

}  // namespace tmsarch
