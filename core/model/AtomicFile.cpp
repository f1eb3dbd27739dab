#include "model/AtomicFile.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/Diagnostic.h"

namespace tmsarch {

void writeFileAtomically(const std::string& path, std::string_view contents) {
  namespace fs = std::filesystem;
  fs::path tmp = fs::path(path);
  tmp += ".tmp-save";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(Diagnostic{path, "", "cannot write the file", "check the folder exists and is writable"});
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    out.flush();
    if (!out) {
      out.close();
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(Diagnostic{path, "", "writing the file failed (disk full?)", "free space and save again"});
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(
        Diagnostic{path, "", "cannot replace the file: " + ec.message(), "check the file is not read-only"});
  }
}

std::string readFile(const std::string& path, const char* what) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec))
    throw InputError(Diagnostic{path, "", std::string("is a folder, not a ") + what, "give the path of the file"});
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(
        Diagnostic{path, "", std::string("cannot open the ") + what, "check the path and the file's permissions"});
  std::stringstream buffer;
  buffer << in.rdbuf();
  if (in.bad())
    throw InputError(Diagnostic{path, "", std::string("cannot read the ") + what, "check the file's permissions"});
  return buffer.str();
}

}  // namespace tmsarch
