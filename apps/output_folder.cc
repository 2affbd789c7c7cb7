#include "apps/output_folder.h"

#include <filesystem>
#include <fstream>

#include "systems/framework/input_error.h"

namespace braver {

void PrepareOutputFolder(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) {
    throw InputError("cannot create the output folder '" + dir + "'" + (ec ? ": " + ec.message() : "") +
                     "; pass a writable --out folder");
  }
  CheckWritableFile((std::filesystem::path(dir) / ".braver-write-check").string());
  std::filesystem::remove(std::filesystem::path(dir) / ".braver-write-check", ec);
}

void CheckWritableFile(const std::string& path) {
  const bool existed = std::filesystem::exists(path);
  {
    std::ofstream f(path, std::ios::app);
    if (!f) throw InputError("cannot write '" + path + "': check that its folder exists and is writable");
  }
  if (!existed) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
}

}  // namespace braver
