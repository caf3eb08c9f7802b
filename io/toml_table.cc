#include "io/toml_table.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <system_error>
#include <utility>

#include "core/base/error.h"

namespace stitchsim {

namespace {

std::string Str(std::string_view s) { return std::string(s); }

// "one of "x", "y", "z"".
std::string OneOf(const Keys& values) { return "must be one of " + Join(values, "\""); }

std::size_t EditDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Byte offset of the 1-based column (counted in code points, as toml++ does) in line.
std::size_t ByteOffset(std::string_view line, std::size_t column) {
  std::size_t code_point = 1;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if ((static_cast<unsigned char>(line[i]) & 0xC0) == 0x80) continue;  // continuation byte
    if (code_point == column) return i;
    ++code_point;
  }
  return line.size();
}

}  // namespace

std::string Join(const Keys& items, std::string_view quote, std::string_view last) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += (i + 1 == items.size()) ? Str(last) : ", ";
    out += Str(quote) + Str(items[i]) + Str(quote);
  }
  return out;
}

std::string Alternatives(const Units& units) {
  Keys keys;
  for (const Unit& u : units) keys.push_back(u.key);
  return Join(keys, "'", " or ");
}

std::optional<std::string_view> Closest(std::string_view key, const Keys& allowed) {
  std::optional<std::string_view> best;
  std::size_t best_distance = 3;  // suggest only for at most 2 edits
  for (std::string_view a : allowed) {
    const std::size_t d = EditDistance(key, a);
    if (d < best_distance) {
      best = a;
      best_distance = d;
    }
  }
  return best;
}

std::string_view TypeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::table:
      return "a table";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

// Source.

Source::Source(std::string_view text, std::string name) : name_(std::move(name)) {
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte order mark
  while (true) {
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines_.push_back(line);
    if (eol == std::string_view::npos) break;
    text.remove_prefix(eol + 1);
  }
}

std::string Source::Show(const toml::node& node) const {
  if (const toml::array* a = node.as_array()) {
    std::string out = "[";
    for (std::size_t i = 0; i < a->size(); ++i) out += (i > 0 ? ", " : "") + Show((*a)[i]);
    return out + "]";
  }
  if (!node.is_table()) {
    if (std::optional<std::string_view> raw = Raw(node.source())) return Str(*raw);
  }
  std::ostringstream os;
  node.visit([&os](const auto& v) { os << v; });
  return os.str();
}

std::optional<std::string_view> Source::Raw(const toml::source_region& r) const {
  if (r.begin.line == 0 || r.begin.line != r.end.line || r.begin.line > lines_.size())
    return std::nullopt;
  const std::string_view line = lines_[r.begin.line - 1];
  const std::size_t b = ByteOffset(line, r.begin.column);
  const std::size_t e = ByteOffset(line, r.end.column);
  if (e <= b) return std::nullopt;
  return line.substr(b, e - b);
}

// Table.

Table::Table(const Source& source, const toml::table& table, std::string label, Keys allowed)
    : source_(source), table_(table), label_(std::move(label)), allowed_(std::move(allowed)) {
  for (auto&& [key, value] : table_) {
    const std::string_view k = key.str();
    if (std::find(allowed_.begin(), allowed_.end(), k) != allowed_.end()) continue;
    std::string message = "unknown key '" + Str(k) + "'";
    if (!value.is_table()) message += " = " + source_.Show(value);
    if (std::optional<std::string_view> hint = Closest(k, allowed_))
      message += " (did you mean '" + Str(*hint) + "'?)";
    Fail(message + "; allowed keys: " + Join(allowed_, ""));
  }
}

void Table::Fail(const std::string& message) const {
  throw Error(source_.name() + ": " + label_ + ": " + message);
}

void Table::FailKey(std::string_view key, const std::string& message) const {
  std::string text = "key '" + Str(key) + "'";
  if (const toml::node* n = table_.get(key)) text += " = " + source_.Show(*n);
  Fail(text + ": " + message);
}

void Table::Require(bool ok, std::string_view key, const std::string& message) const {
  if (!ok) FailKey(key, message);
}

void Table::WrongType(std::string_view key, const toml::node& n,
                      const std::string& expected) const {
  std::string got = Str(TypeName(n));
  if (const toml::array* a = n.as_array()) got += " of " + std::to_string(a->size()) + " entries";
  FailKey(key, "wrong type: expected " + expected + ", got " + got);
}

bool Table::Has(std::string_view key) const { return table_.contains(key); }

const toml::node* Table::Take(std::string_view key) {
  const toml::node* n = table_.get(key);
  if (n != nullptr) read_.insert(Str(key));
  return n;
}

std::string Table::Shown(std::string_view key, const std::string& fallback) const {
  const toml::node* n = table_.get(key);
  return n != nullptr ? source_.Show(*n) : fallback;
}

std::optional<std::string> Table::String(std::string_view key) {
  const toml::node* n = Take(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_string()) WrongType(key, *n, "a string");
  return n->as_string()->get();
}

std::string Table::RequiredString(std::string_view key, const std::string& what) {
  std::optional<std::string> s = String(key);
  if (!s) Fail("missing key '" + Str(key) + "' (" + what + ")");
  return *s;
}

std::optional<double> Table::Number(std::string_view key) {
  const toml::node* n = Take(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_number()) WrongType(key, *n, "a number");
  const double v =
      n->is_integer() ? static_cast<double>(n->as_integer()->get()) : n->as_floating_point()->get();
  Require(std::isfinite(v), key, "must be a finite number");
  return v;
}

double Table::RequiredNumber(std::string_view key, const std::string& what) {
  std::optional<double> v = Number(key);
  if (!v) Fail("missing key '" + Str(key) + "' (" + what + ")");
  return *v;
}

std::optional<int> Table::Integer(std::string_view key) {
  const toml::node* n = Take(key);
  if (n == nullptr) return std::nullopt;
  if (!n->is_integer()) WrongType(key, *n, "an integer");
  const std::int64_t v = n->as_integer()->get();
  Require(v >= std::numeric_limits<int>::min() && v <= std::numeric_limits<int>::max(), key,
          "out of range: must fit a 32-bit integer");
  return static_cast<int>(v);
}

int Table::RequiredInteger(std::string_view key, const std::string& what) {
  std::optional<int> v = Integer(key);
  if (!v) Fail("missing key '" + Str(key) + "' (" + what + ")");
  return *v;
}

std::optional<Vec3> Table::Vector(std::string_view key) {
  const toml::node* n = Take(key);
  if (n == nullptr) return std::nullopt;
  const toml::array* a = n->as_array();
  const std::string expected = "an array of 3 numbers [x, y, z]";
  if (a == nullptr || a->size() != 3) WrongType(key, *n, expected);
  Vec3 v{};
  for (std::size_t i = 0; i < 3; ++i) {
    const toml::node& e = (*a)[i];
    const std::string entry = "entry " + std::to_string(i + 1) + " ";
    if (!e.is_number())
      FailKey(key, "wrong type: " + entry + "is " + Str(TypeName(e)) + "; expected " + expected);
    v[i] =
        e.is_integer() ? static_cast<double>(e.as_integer()->get()) : e.as_floating_point()->get();
    Require(std::isfinite(v[i]), key, entry + "is not finite; must be finite numbers");
  }
  return v;
}

std::optional<int> Table::Enum(std::string_view key, const Keys& values) {
  std::optional<std::string> s = String(key);
  if (!s) return std::nullopt;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (*s == values[i]) return static_cast<int>(i);
  FailKey(key, OneOf(values));
}

int Table::RequiredEnum(std::string_view key, const Keys& values, const std::string& what) {
  std::optional<int> v = Enum(key, values);
  if (!v) Fail("missing key '" + Str(key) + "' (" + what + "; " + OneOf(values) + ")");
  return *v;
}

std::optional<std::vector<std::string>> Table::StringArray(std::string_view key) {
  const toml::node* n = Take(key);
  if (n == nullptr) return std::nullopt;
  const toml::array* a = n->as_array();
  if (a == nullptr) WrongType(key, *n, "an array of strings");
  std::vector<std::string> out;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::node& e = (*a)[i];
    if (!e.is_string())
      FailKey(key, "wrong type: entry " + std::to_string(i + 1) + " is " + Str(TypeName(e)) +
                       "; expected an array of strings");
    out.push_back(e.as_string()->get());
  }
  return out;
}

const Unit* Table::FindUnit(const Units& units) const {
  const Unit* found = nullptr;
  for (const Unit& u : units) {
    if (!Has(u.key)) continue;
    if (found != nullptr)
      Fail("keys '" + Str(found->key) + "' = " + Shown(found->key, "") + " and '" + Str(u.key) +
           "' = " + Shown(u.key, "") + " are both given: give exactly one of " +
           Alternatives(units));
    found = &u;
  }
  return found;
}

std::optional<Given<double>> Table::Quantity(const Units& units) {
  const Unit* u = FindUnit(units);
  if (u == nullptr) return std::nullopt;
  const double v = *Number(u->key);
  return Given<double>{u->key, v, v * u->to_si};
}

Given<double> Table::RequiredQuantity(const Units& units, const std::string& what) {
  std::optional<Given<double>> q = Quantity(units);
  if (!q) Fail("missing key " + Alternatives(units) + " (" + what + ")");
  return *q;
}

std::optional<Given<Vec3>> Table::VectorQuantity(const Units& units) {
  const Unit* u = FindUnit(units);
  if (u == nullptr) return std::nullopt;
  const Vec3 v = *Vector(u->key);
  return Given<Vec3>{u->key, v, {v[0] * u->to_si, v[1] * u->to_si, v[2] * u->to_si}};
}

Given<Vec3> Table::RequiredVectorQuantity(const Units& units, const std::string& what) {
  std::optional<Given<Vec3>> q = VectorQuantity(units);
  if (!q) Fail("missing key " + Alternatives(units) + " (" + what + ")");
  return *q;
}

void Table::Forbid(const Units& units, const std::string& reason) const {
  for (const Unit& u : units)
    if (Has(u.key)) FailKey(u.key, reason);
}

void Table::Finish() const {
  for (auto&& [key, value] : table_) {
    (void)value;
    if (read_.count(Str(key.str())) == 0)
      FailKey(key.str(), "not used with the other keys given; allowed keys: " + Join(allowed_, ""));
  }
}

namespace {

Error SyntaxError(const std::string& name, const toml::parse_error& e) {
  const toml::source_position& p = e.source().begin;
  return Error(name + ":" + std::to_string(p.line) + ":" + std::to_string(p.column) +
               ": TOML syntax error: " + ShowText(Str(e.description()), 200));
}

}  // namespace

toml::table ParseTomlText(std::string_view text, const std::string& name) {
#if TOML_EXCEPTIONS
  try {
    return toml::parse(text, std::string_view(name));
  } catch (const toml::parse_error& e) {
    throw SyntaxError(name, e);
  }
#else
  toml::parse_result result = toml::parse(text, std::string_view(name));
  if (!result) throw SyntaxError(name, result.error());
  return std::move(result).table();
#endif
}

std::string ReadTextFile(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw Error(path + ": cannot read " + what + ": it is a directory");
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw Error(path + ": cannot read " + what +
                ": not a regular file (a device, a pipe or a socket); give a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot open " + what + ": " + std::string(std::strerror(errno)));
  // Read at most one byte more than the limit, so that a file growing while it is read is
  // refused too.
  std::string text(kMaxInputBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad())
    throw Error(path + ": cannot read " + what + ": " + std::string(std::strerror(errno)));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxInputBytes)
    throw Error(path + ": " + what + " larger than " + std::to_string(kMaxInputBytes >> 20) +
                " MiB; scene and material files are small text files");
  return text;
}

}  // namespace stitchsim
