#include "landergait/common/file_output.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "landergait/common/input_error.hpp"

namespace landergait {

namespace fs = std::filesystem;

namespace {
// Flushes and closes, then reports what went wrong, if anything.
void finish(std::ofstream& out, const std::string& name) {
  out.flush();
  const bool written = static_cast<bool>(out);
  const int error = errno;
  out.close();
  if (!written || out.fail())
    throw OutputError(name + ": write failed" + (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
}
}  // namespace

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (fs::exists(st) && fs::is_directory(st)) throw OutputError(path + ": is a folder, expected a file name");
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    std::ofstream out(path, std::ios::binary);
    if (!out) throw OutputError(path + ": cannot write file: " + std::strerror(errno));
    errno = 0;
    write(out);
    finish(out, path);
    return;
  }
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw OutputError(path + ": cannot write file: " + std::strerror(errno));
    errno = 0;
    write(out);
    finish(out, path);
    fs::rename(tmp, path, ec);
    if (ec) throw OutputError(path + ": cannot replace file: " + ec.message());
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
}

void write_file_atomically(const std::string& path, const std::string& content) {
  write_file_atomically(path, [&content](std::ostream& out) { out << content; });
}

}  // namespace landergait
