#ifndef STITCHSIM_IO_JSON_H_
#define STITCHSIM_IO_JSON_H_

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace stitchsim {

// JSON documents are nlohmann::ordered_json (keys in the order they were set); DumpJson writes
// one compactly: numbers in their shortest round-trip form, NaN and Inf as null (JSON has no
// such value), invalid UTF-8 in a string replaced by U+FFFD rather than an error.
using Json = nlohmann::ordered_json;
std::string DumpJson(const Json& j);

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
