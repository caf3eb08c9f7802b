#ifndef STITCHSIM_VERIFICATION_REPORTS_REPORT_UTIL_H_
#define STITCHSIM_VERIFICATION_REPORTS_REPORT_UTIL_H_

#include <functional>
#include <string>
#include <vector>

#include "core/base/parallel.h"
#include "io/plot.h"

namespace stitchsim::reports {

// Where a report goes and what it is stamped with (filled by app/report.cc).
struct ReportContext {
  std::string out_dir = "reports";
  int jobs = 1;           // independent runs of a sweep executed at once
  std::string command;    // the command line that made the report
  std::string commit;     // git describe --always --dirty of the source tree, or "unknown"
  std::string machine;    // "host, N cores"
  std::string date;       // UTC
  std::string bench_dir;  // the folder of the benchmark programs (the speed report runs them)
  // Uncommitted changes in the source tree (the app refuses them unless --allow-dirty); the
  // header then says that the numbers belong to no commit.
  bool dirty = false;
  // --quick: every sweep cut to its first settings and the needle meshes halved, so that CI
  // can run every report in a minute or two. The header says so; not a report to publish.
  bool quick = false;
  // One line per finished run (stderr in the app); Progress serialises the calls.
  std::function<void(const std::string&)> progress;
  void Progress(const std::string& line) const;
};

// Independent runs of a sweep: ParallelFor (core/base/parallel.h).

// The settings of a sweep: all of them, or with ctx.quick the first `quick` ones.
template <class T>
std::vector<T> Sweep(const ReportContext& ctx, std::vector<T> all, std::size_t quick) {
  if (ctx.quick && all.size() > quick) all.resize(quick);
  return all;
}

// "a, b, c" of a sweep's values (for the settings lines of a header).
std::string List(const std::vector<double>& values, int digits = 4);

// "%.*g" of v; "n/a" for a NaN, "inf" / "-inf".
std::string Num(double v, int digits = 4);

// A markdown table.
std::string MdTable(const std::vector<std::string>& head,
                    const std::vector<std::vector<std::string>>& rows);

// CSV text: optional '#' comment lines, the header, the rows (cells as given).
std::string CsvText(const std::vector<std::string>& comments, const std::vector<std::string>& head,
                    const std::vector<std::vector<std::string>>& rows);

// The report's head: title, the "generated, do not edit" line, command, commit, date, machine
// and the settings (one bullet each), and the note on timings.
std::string ReportHeader(const ReportContext& ctx, const std::string& title,
                         const std::vector<std::string>& settings);

// Writes ctx.out_dir/<file> (atomically, folders created).
void WriteReportFile(const ReportContext& ctx, const std::string& file, const std::string& text);

// Draws spec (spec.csv and spec.png are file names inside ctx.out_dir) and returns the
// markdown for it: the image, or the reason the PNG is missing.
std::string Figure(const ReportContext& ctx, PlotSpec spec, const std::string& caption);

// Observed order of a sequence e(h) ~ C h^p from two points: log(e1 / e2) / log(h1 / h2); NaN
// when an error is not positive.
double ObservedOrder(double e1, double h1, double e2, double h2);

// Richardson extrapolation of three values f1, f2, f3 at h1 > h2 > h3 with a constant ratio
// r = h1/h2 = h2/h3 (or close: the order from the differences assumes it).
struct Richardson {
  bool monotone = false;      // the differences f2 - f1, f3 - f2 have one sign and shrink
  double order = 0.0;         // p = log((f2 - f1) / (f3 - f2)) / log(r)
  double extrapolated = 0.0;  // f3 + (f3 - f2) / (r^p - 1)
};
Richardson Extrapolate(double f1, double f2, double f3, double r);

// Wall-clock seconds since construction.
class Timer {
 public:
  Timer();
  double Seconds() const;

 private:
  double start_;
};

}  // namespace stitchsim::reports

#endif  // STITCHSIM_VERIFICATION_REPORTS_REPORT_UTIL_H_
