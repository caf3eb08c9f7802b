#include "io/json.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/base/error.h"

namespace stitchsim {

std::string DumpJson(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

void WriteFileAtomic(const std::string& path, std::string_view text) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code mk;
  if (!parent.empty()) std::filesystem::create_directories(parent, mk);
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary | std::ios::trunc);
    if (!f) throw Error("cannot write '" + tmp + "'");
    errno = 0;
    f.write(text.data(), static_cast<std::streamsize>(text.size()));
    f.flush();
    if (!f) {
      const int err = errno ? errno : EIO;
      f.close();
      std::remove(tmp.c_str());  // no partial file left behind
      throw Error("writing '" + path + "' failed: " + std::strerror(err));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::remove(tmp.c_str());
    throw Error("cannot rename '" + tmp + "' to '" + path + "': " + ec.message());
  }
}

namespace {

// Creates and removes `probe`; "" or the reason it could not be created.
std::string Probe(const std::string& probe) {
  errno = 0;
  std::FILE* f = std::fopen(probe.c_str(), "wb");
  if (!f) return std::strerror(errno ? errno : EIO);
  std::fclose(f);
  std::remove(probe.c_str());
  return "";
}

}  // namespace

void CheckWritableFile(const std::string& path, const std::string& what) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code mk;
  if (!parent.empty()) std::filesystem::create_directories(parent, mk);
  if (std::filesystem::is_directory(path))
    throw Error(what + " '" + path + "': is a folder; a file name is needed");
  const std::string why = Probe(path + ".tmp");
  if (!why.empty())
    throw Error(what + " '" + path + "': cannot write there (" + why +
                (mk ? "; creating its folder: " + mk.message() : std::string()) +
                "); nothing was run");
}

void CheckWritableDir(const std::string& dir, const std::string& what) {
  std::error_code mk;
  std::filesystem::create_directories(dir, mk);
  if (!std::filesystem::is_directory(dir))
    throw Error(what + " '" + dir + "': cannot create the folder (" +
                (mk ? mk.message() : std::string("not a folder")) + "); nothing was run");
  const std::string why = Probe(dir + "/.stitchsim-write-test");
  if (!why.empty())
    throw Error(what + " '" + dir + "': cannot write in the folder (" + why + "); nothing was run");
}

}  // namespace stitchsim
