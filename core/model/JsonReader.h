#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/model/Diagnostic.h"

namespace tmsarch {

// Reads typed values out of a parsed JSON document while collecting located
// diagnostics instead of stopping at the first problem. Every accessor takes
// the JSON pointer of the containing object so messages point at the value;
// a missing key is reported at the pointer where it belongs (".../key").
class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}

  void error(const std::string& pointer, std::string message, std::string fix);
  void add(Diagnostic d) { diagnostics_.push_back(std::move(d)); }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }
  const std::string& file() const { return file_; }

  // Reports keys of `obj` that are not in `known` (typos must not pass silently).
  void checkKeys(const nlohmann::json& obj, const std::string& pointer, const std::vector<std::string>& known);

  std::optional<std::string> string(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                    bool required);
  // A finite number within [min, max].
  std::optional<double> number(const nlohmann::json& obj, const std::string& pointer, const char* key, bool required,
                               double min, double max);
  std::optional<std::int64_t> integer(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                      bool required, std::int64_t min, std::int64_t max);
  // Any non-negative whole number up to 2^64 - 1 (seeds).
  std::optional<std::uint64_t> unsignedInteger(const nlohmann::json& obj, const std::string& pointer, const char* key,
                                               bool required);
  std::optional<bool> boolean(const nlohmann::json& obj, const std::string& pointer, const char* key, bool required);
  const nlohmann::json* object(const nlohmann::json& obj, const std::string& pointer, const char* key, bool required);
  const nlohmann::json* array(const nlohmann::json& obj, const std::string& pointer, const char* key, bool required);

  static std::string escapePointer(std::string_view key);  // RFC 6901: ~ -> ~0, / -> ~1
  static std::string formatNumber(double v);
  // Text safe to print and to store in JSON: bytes outside printable ASCII
  // become \xNN, long text is cut.
  static std::string printable(std::string_view text, std::size_t maxLength = 80);
  // The entry of `candidates` closest to `word` by edit distance, when it is
  // close enough to be a likely typo; empty otherwise.
  static std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

  // A JSON syntax error located by line and column.
  static Diagnostic parseErrorDiagnostic(std::string_view text, const std::string& file, std::size_t byte,
                                         const std::string& what);
  // Parses a whole document. Throws InputError for a syntax error (line and
  // column), a number too large for a double (line and column) and for keys
  // that occur twice in one object (JSON pointer; the parser would silently
  // keep only the last value).
  static nlohmann::json parseDocument(std::string_view text, const std::string& file);

 private:
  const nlohmann::json* member(const nlohmann::json& obj, const std::string& pointer, const char* key, bool required,
                               const char* expected);

  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace tmsarch
