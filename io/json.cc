#include "io/json.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace stitchsim {

void JsonWriter::Separator() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (!first_.empty()) {
    if (!first_.back()) out_ += ',';
    first_.back() = false;
  }
}

JsonWriter& JsonWriter::BeginObject() {
  Separator();
  out_ += '{';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::EndObject() {
  first_.pop_back();
  out_ += '}';
  return *this;
}
JsonWriter& JsonWriter::BeginArray() {
  Separator();
  out_ += '[';
  first_.push_back(true);
  return *this;
}
JsonWriter& JsonWriter::EndArray() {
  first_.pop_back();
  out_ += ']';
  return *this;
}
JsonWriter& JsonWriter::Key(std::string_view k) {
  Value(k);
  out_ += ':';
  after_key_ = true;
  return *this;
}
JsonWriter& JsonWriter::Value(double v) {
  Separator();
  if (!std::isfinite(v)) {
    out_ += "null";
    return *this;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  out_ += buf;
  return *this;
}
JsonWriter& JsonWriter::Value(long long v) {
  Separator();
  out_ += std::to_string(v);
  return *this;
}
JsonWriter& JsonWriter::Value(bool v) {
  Separator();
  out_ += v ? "true" : "false";
  return *this;
}
JsonWriter& JsonWriter::Null() {
  Separator();
  out_ += "null";
  return *this;
}
JsonWriter& JsonWriter::Value(std::string_view v) {
  Separator();
  out_ += '"';
  for (char c : v) {
    switch (c) {
      case '"':
        out_ += "\\\"";
        break;
      case '\\':
        out_ += "\\\\";
        break;
      case '\n':
        out_ += "\\n";
        break;
      case '\t':
        out_ += "\\t";
        break;
      case '\r':
        out_ += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out_ += buf;
        } else {
          out_ += c;
        }
    }
  }
  out_ += '"';
  return *this;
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
