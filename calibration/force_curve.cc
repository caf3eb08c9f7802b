#include "calibration/force_curve.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/base/error.h"

namespace stitchsim::calibration {

namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) {
    const auto a = field.find_first_not_of(" \t\r");
    const auto b = field.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? std::string() : field.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

bool Blank(const std::string& line) { return line.find_first_not_of(" \t\r") == std::string::npos; }

}  // namespace

ForceCurve ReadForceCurve(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw Error(path + ": not a regular file; the force curve must be a CSV file");
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open the force curve file");
  ForceCurve c;
  c.source = path;
  std::string line;
  int line_no = 0;
  int col_d = -1, col_f = -1;
  double to_m = 1.0;
  std::size_t num_cols = 0;
  std::string d_name;
  while (std::getline(in, line)) {
    ++line_no;
    if (Blank(line)) continue;
    if (line[0] == '#') {
      c.comments.push_back(line.substr(1));
      continue;
    }
    const std::vector<std::string> f = SplitCsv(line);
    if (col_f < 0 && col_d < 0 && num_cols == 0) {  // the header
      num_cols = f.size();
      for (std::size_t k = 0; k < f.size(); ++k) {
        if (f[k] == "displacement_mm" || f[k] == "displacement_m") {
          if (col_d >= 0)
            throw Error(path + ":" + std::to_string(line_no) + ": two displacement columns ('" +
                        d_name + "' and '" + ShowText(f[k]) + "'); give one");
          col_d = static_cast<int>(k);
          d_name = f[k];
          to_m = f[k] == "displacement_mm" ? 1e-3 : 1.0;
        } else if (f[k] == "force_N") {
          col_f = static_cast<int>(k);
        }
      }
      if (col_d < 0 || col_f < 0) {
        std::string found;
        for (const std::string& s : f) found += (found.empty() ? "'" : ", '") + ShowText(s) + "'";
        throw Error(path + ":" + std::to_string(line_no) + ": the header names the columns " +
                    found +
                    "; needed: " + (col_d < 0 ? "'displacement_mm' (or 'displacement_m')" : "") +
                    (col_d < 0 && col_f < 0 ? " and " : "") + (col_f < 0 ? "'force_N'" : ""));
      }
      continue;
    }
    if (f.size() != num_cols)
      throw Error(path + ":" + std::to_string(line_no) + ": " + std::to_string(f.size()) +
                  " fields, the header has " + std::to_string(num_cols));
    double v[2];
    const int cols[2] = {col_d, col_f};
    for (int k = 0; k < 2; ++k) {
      const std::string& s = f[cols[k]];
      char* end = nullptr;
      errno = 0;
      v[k] = std::strtod(s.c_str(), &end);
      if (s.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v[k]))
        throw Error(path + ":" + std::to_string(line_no) + ": column '" +
                    (k == 0 ? d_name : std::string("force_N")) + "': value '" + ShowText(s) +
                    "' is not a finite number");
    }
    const double d = v[0] * to_m;
    // Plausible for a needle through a foam core: up to 1 m of travel, 1 MN of force.
    if (std::abs(d) > 1.0)
      throw Error(path + ":" + std::to_string(line_no) + ": column '" + d_name + "': value " +
                  ShowNumber(v[0]) + " is outside the plausible range |d| <= 1 m");
    if (std::abs(v[1]) > 1e6)
      throw Error(path + ":" + std::to_string(line_no) + ": column 'force_N': value " +
                  ShowNumber(v[1]) + " is outside the plausible range |F| <= 1e6 N");
    if (!c.displacement.empty() && !(d > c.displacement.back()))
      throw Error(path + ":" + std::to_string(line_no) + ": column '" + d_name + "': value " +
                  f[col_d] + " does not increase (the row before has " +
                  ShowNumber(c.displacement.back() / to_m) +
                  "); the displacement must increase strictly");
    c.displacement.push_back(d);
    c.force.push_back(v[1]);
  }
  if (num_cols == 0) throw Error(path + ": no header line (displacement_mm,force_N) and no data");
  if (static_cast<int>(c.displacement.size()) < kMinPoints)
    throw Error(path + ": " + std::to_string(c.displacement.size()) +
                " data rows; a force curve needs at least " + std::to_string(kMinPoints));
  return c;
}

void WriteForceCurve(const std::string& path, const ForceCurve& curve) {
  std::ofstream out(path);
  if (!out) throw Error(path + ": cannot write the force curve file");
  for (const std::string& s : curve.comments) out << '#' << s << '\n';
  out << "displacement_mm,force_N\n";
  char buf[64];
  for (std::size_t i = 0; i < curve.displacement.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.9g,%.9g\n", curve.displacement[i] * 1e3, curve.force[i]);
    out << buf;
  }
  out.flush();
  if (!out) throw Error(path + ": writing the force curve failed");
}

}  // namespace stitchsim::calibration
