#ifndef STITCHSIM_IO_JSON_H_
#define STITCHSIM_IO_JSON_H_

#include <string>
#include <string_view>
#include <vector>

namespace stitchsim {

// A small streaming JSON writer: objects and arrays with proper string escaping; numbers with
// 17 significant digits (round-trip); NaN and Inf are written as null (JSON has no such value).
class JsonWriter {
 public:
  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view k);
  JsonWriter& Value(double v);
  JsonWriter& Value(long long v);
  JsonWriter& Value(int v) { return Value(static_cast<long long>(v)); }
  JsonWriter& Value(long v) { return Value(static_cast<long long>(v)); }
  JsonWriter& Value(bool v);
  JsonWriter& Value(std::string_view v);
  JsonWriter& Value(const char* v) { return Value(std::string_view(v)); }
  JsonWriter& Null();
  template <typename T>
  JsonWriter& Field(std::string_view k, const T& v) {
    Key(k);
    return Value(v);
  }
  const std::string& str() const { return out_; }

 private:
  void Separator();
  std::string out_;
  std::vector<bool> first_;  // per open container: no element written yet
  bool after_key_ = false;
};

// Writes text to path atomically (a temporary file renamed over it), so a reader never sees a
// half-written file; creates the parent folders. Throws Error naming the path on failure.
void WriteFileAtomic(const std::string& path, std::string_view text);

// Checks, before any work, that an output can be written: for a file, that its temporary
// (path + ".tmp", what WriteFileAtomic writes first) can be created in its folder (created
// when missing); for a folder, that it exists or can be created and takes a file. Nothing is
// left behind but the folders. Throws Error naming `what` (the option, e.g. "--json"), the path
// and the system's reason.
void CheckWritableFile(const std::string& path, const std::string& what);
void CheckWritableDir(const std::string& dir, const std::string& what);

}  // namespace stitchsim

#endif  // STITCHSIM_IO_JSON_H_
