#pragma once

#include <string>
#include <string_view>

namespace tmsarch {

// Writes `contents` to a temporary file beside `path` and renames it over
// `path`, so a reader never sees a half-written file and a failed write
// leaves the old file intact. Throws InputError naming the file on failure.
void writeFileAtomically(const std::string& path, std::string_view contents);

// Reads a whole file; throws InputError naming the file when it cannot.
std::string readFile(const std::string& path, const char* what = "file");

}  // namespace tmsarch
