#ifndef STITCHSIM_IO_TOML_TABLE_H_
#define STITCHSIM_IO_TOML_TABLE_H_

#include <toml++/toml.h>

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/model/scene.h"

namespace stitchsim {

// A unit-aware reader for the keys of one TOML table, for input files whose every error must
// name the file, the table, the key, the value as written and what is allowed.
//
// A Table is built with the keys its table may hold and checks, throwing Error on the first
// problem:
//   - unknown keys, at construction, with a hint at the closest allowed key when it is at most
//     2 edits away and the list of allowed keys: "unknown key 'aera_mm2' = 0.5 (did you mean
//     'area_mm2'?); allowed keys: name, ...";
//   - types: each getter expects one type ("wrong type: expected a number, got a string");
//     numbers must be finite (integers are accepted as numbers), integers must fit 32 bits,
//     vectors are arrays of exactly 3 numbers, enumerations must be one of the allowed strings;
//   - units in key names: a quantity is given under exactly one of its unit variants (area_mm2
//     or area_m2, ...); two variants at once are an error, and the value is converted to SI;
//   - ranges: the caller's Require(ok, key, what is allowed);
//   - Finish(): every key present was read (a key that is allowed but does not apply).
// Missing required keys are reported as "missing key '<key>' (<what it is>)".
//
// Errors about a key's value have the form
//   <file>: <table>: key '<key>' = <value as written>: <what is allowed>
// e.g. "scenes/a.toml: [[chain]] #1 'yarn': key 'area_mm2' = -0.5: must be > 0 (cross-section
// area)", where <table> is the label given to the Table and the value is quoted verbatim from
// the file text (see Source).

using Keys = std::vector<std::string_view>;

// One unit variant of a quantity: its key and the factor that converts its value to SI.
struct Unit {
  std::string_view key;
  double to_si;
};
using Units = std::vector<Unit>;

// "a, b, c" with each item wrapped in quote; last separates the last two items.
std::string Join(const Keys& items, std::string_view quote, std::string_view last = ", ");

// "'area_mm2' or 'area_m2'".
std::string Alternatives(const Units& units);

// The allowed key closest to an unknown one, if it is close enough to be a likely typo (at most
// 2 edits).
std::optional<std::string_view> Closest(std::string_view key, const Keys& allowed);

// "a string", "an integer", "a float", ... for messages.
std::string_view TypeName(const toml::node& n);

// The file text and its name, to quote values as written in messages. Keeps views into text,
// which must outlive it.
class Source {
 public:
  Source(std::string_view text, std::string name);

  const std::string& name() const { return name_; }

  // A value as written in the file: scalars verbatim from the text, arrays entry by entry.
  std::string Show(const toml::node& node) const;

 private:
  std::optional<std::string_view> Raw(const toml::source_region& r) const;

  std::string name_;
  std::vector<std::string_view> lines_;
};

// A value given under one of a quantity's unit variants: the key used, the value as given and
// the value in SI.
template <typename T>
struct Given {
  std::string_view key;
  T value;
  T si;
};

// Reads the keys of one TOML table with type, unit and range checks; every error names the
// file, the table (label), the key, the value and what is allowed. Unknown keys are reported
// when the reader is constructed; Finish() checks that every key present was read. Keeps
// references to source and table, which must outlive it.
class Table {
 public:
  Table(const Source& source, const toml::table& table, std::string label, Keys allowed);

  [[noreturn]] void Fail(const std::string& message) const;

  // "key 'k' = <value as written>: message".
  [[noreturn]] void FailKey(std::string_view key, const std::string& message) const;

  void Require(bool ok, std::string_view key, const std::string& message) const;

  [[noreturn]] void WrongType(std::string_view key, const toml::node& n,
                              const std::string& expected) const;

  bool Has(std::string_view key) const;

  // The value of key (nullptr if absent), marked as read.
  const toml::node* Take(std::string_view key);

  // The value as written, for messages ("0.1"), or fallback if the key is absent.
  std::string Shown(std::string_view key, const std::string& fallback) const;

  // The getters return std::nullopt if the key is absent; the Required ones fail then, with
  // what in the message.
  std::optional<std::string> String(std::string_view key);
  std::string RequiredString(std::string_view key, const std::string& what);

  // A finite number; integers are accepted.
  std::optional<double> Number(std::string_view key);
  double RequiredNumber(std::string_view key, const std::string& what);

  std::optional<int> Integer(std::string_view key);
  int RequiredInteger(std::string_view key, const std::string& what);

  // An array of 3 finite numbers.
  std::optional<Vec3> Vector(std::string_view key);

  // The index in values of the string given for key.
  std::optional<int> Enum(std::string_view key, const Keys& values);
  int RequiredEnum(std::string_view key, const Keys& values, const std::string& what);

  std::optional<std::vector<std::string>> StringArray(std::string_view key);

  // A quantity given under exactly one of its unit variants, with its value in SI.
  std::optional<Given<double>> Quantity(const Units& units);
  Given<double> RequiredQuantity(const Units& units, const std::string& what);
  std::optional<Given<Vec3>> VectorQuantity(const Units& units);
  Given<Vec3> RequiredVectorQuantity(const Units& units, const std::string& what);

  // Keys that are allowed in the table but not with the other values given.
  void Forbid(const Units& units, const std::string& reason) const;

  // Every key present must have been read (a safety net: keys that are allowed in the table but
  // do not apply are reported where they are read, with the reason).
  void Finish() const;

 private:
  // The unit variant given (at most one may be), or nullptr.
  const Unit* FindUnit(const Units& units) const;

  const Source& source_;
  const toml::table& table_;
  std::string label_;
  Keys allowed_;
  std::set<std::string> read_;
};

// Parses TOML text; a syntax error throws Error "<name>:<line>:<column>: TOML syntax error: ...".
toml::table ParseTomlText(std::string_view text, const std::string& name);

// The whole file; throws Error "<path>: cannot open <what>: <reason>" (or read, or a directory,
// or not a regular file: /dev/zero and pipes are refused before any byte is read), and for a
// file larger than kMaxInputBytes (read no further than that).
inline constexpr std::size_t kMaxInputBytes = std::size_t{16} << 20;  // 16 MiB
std::string ReadTextFile(const std::string& path, const std::string& what);

}  // namespace stitchsim

#endif  // STITCHSIM_IO_TOML_TABLE_H_
