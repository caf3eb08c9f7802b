// The speed report: every Google Benchmark program of bench/, run once each, as a generated
// page of medians with their counters.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "io/json.h"
#include "verification/reports/reports.h"

namespace stitchsim::reports {

namespace {

// The benchmark programs, what they time, and the repetitions of each benchmark (the bundle
// pulls take seconds each: one run).
struct BenchProgram {
  const char* name;
  const char* what;
  int repetitions;
};
constexpr BenchProgram kPrograms[] = {
    {"bench_truss", "truss chains: force kernel, whole explicit step, set-up", 3},
    {"bench_axisym", "axisymmetric foam quads: force loop, trial forces, stable increment, step",
     3},
    {"bench_foam", "crushable foam material points alone", 3},
    {"bench_contact", "yarn on the analytical die: broad phase and active segments", 3},
    {"bench_needle", "foam nodes against the needle surface", 3},
    {"bench_bundle", "fibre bundles pulled over the die (whole runs)", 1},
};

// Runs `command` and returns its standard output; throws Error when it cannot run or exits
// non-zero.
std::string Capture(const std::string& command) {
  FILE* p = popen(command.c_str(), "r");
  if (!p) throw Error("speed report: cannot run " + command);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  const int status = pclose(p);
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw Error("speed report: `" + command + "` failed (status " + std::to_string(status) + ")");
  return out;
}

std::string Quote(const std::string& s) { return "'" + s + "'"; }

// A benchmark's counters other than the timing fields, "name = value" each.
std::string Counters(const Json& b) {
  static const char* const kFields[] = {"name",
                                        "family_index",
                                        "run_name",
                                        "run_type",
                                        "repetitions",
                                        "threads",
                                        "aggregate_name",
                                        "aggregate_unit",
                                        "iterations",
                                        "real_time",
                                        "cpu_time",
                                        "time_unit",
                                        "repetition_index",
                                        "per_family_instance_index"};
  std::string s;
  for (const auto& [key, value] : b.items()) {
    bool field = false;
    for (const char* f : kFields) field = field || key == f;
    if (field || !value.is_number()) continue;
    s += (s.empty() ? "" : ", ") + key + " = " + Num(value.get<double>(), 4);
  }
  return s;
}

// Runs one program (with ctx.quick its first benchmark only, as briefly as the library allows)
// and returns its section; keeps its JSON output beside the page.
std::string RunProgram(const ReportContext& ctx, const BenchProgram& p, std::string* host,
                       Json* results) {
  const std::string bin = ctx.bench_dir + "/" + p.name;
  if (!std::filesystem::exists(bin))
    throw Error("speed report: " + bin +
                " does not exist (the benchmarks are built with -DSTITCHSIM_BUILD_BENCH=ON, the "
                "default; ./stitchsim builds them)");
  std::string filter;
  if (ctx.quick) {
    std::istringstream list(Capture(Quote(bin) + " --benchmark_list_tests"));
    std::getline(list, filter);
    filter = "^" + filter + "$";
  }
  const std::string json_file = std::string("speed_") + p.name + ".json";
  const std::string out_path = ctx.out_dir + "/" + json_file;
  std::string cmd = Quote(bin) + " --benchmark_out=" + Quote(out_path) +
                    " --benchmark_out_format=json --benchmark_format=console";
  const int reps = ctx.quick ? 1 : p.repetitions;
  if (reps > 1)
    cmd += " --benchmark_repetitions=" + std::to_string(reps) +
           " --benchmark_report_aggregates_only=true";
  if (ctx.quick) cmd += " --benchmark_min_time=0.001 --benchmark_filter=" + Quote(filter);
  ctx.Progress("speed: " + std::string(p.name));
  Capture(cmd + " 2>&1");
  // The library writes a counter's undefined aggregate (the coefficient of variation of a
  // constant, say) as a bare NaN, which is not JSON: read as null.
  std::ifstream in(out_path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const char* bare : {"-Infinity", "Infinity", "NaN"})
    for (std::size_t at; (at = text.find(std::string(": ") + bare)) != std::string::npos;)
      text.replace(at + 2, std::string(bare).size(), "null");
  const Json doc = Json::parse(text, nullptr, false);
  if (doc.is_discarded() || !doc.contains("benchmarks"))
    throw Error("speed report: " + out_path + " is not Google Benchmark JSON");
  if (host->empty() && doc.contains("context")) {
    const Json& c = doc["context"];
    *host = c.value("host_name", std::string("?")) + ", " + std::to_string(c.value("num_cpus", 0)) +
            " CPUs at " + std::to_string(c.value("mhz_per_cpu", 0)) +
            " MHz, benchmark library build " + c.value("library_build_type", std::string("?"));
  }
  *results = doc["benchmarks"];
  std::vector<std::vector<std::string>> rows;
  for (const Json& b : doc["benchmarks"]) {
    if (reps > 1 && b.value("aggregate_name", std::string()) != "median") continue;
    const std::string unit = b.value("time_unit", std::string("ns"));
    std::string name = "`";
    name += b.value("run_name", b.value("name", std::string("?")));
    name += "`";
    rows.push_back({name, Num(b.value("real_time", 0.0), 4) + " " + unit,
                    Num(b.value("cpu_time", 0.0), 4) + " " + unit, Counters(b)});
  }
  std::string s = "## " + std::string(p.name) + "\n\n" + p.what + " (bench/" + p.name + ".cc; " +
                  (reps > 1 ? "median of " + std::to_string(reps) + " repetitions" : "one run") +
                  "; the library's own JSON: " + json_file + ").\n\n";
  s += MdTable({"benchmark", "wall time", "CPU time", "counters"}, rows);
  return s + "\n";
}

// The bundles in closed packing pulled in 0.1 s beside the thesis's Table 5.3 (run time
// normalised by the one-fibre run's) and Table 5.4 (E_VD / E_W); empty when they were not run.
std::string BundleSection(const Json& bundle) {
  struct Thesis {
    int fibres;
    double normalised_time, vd_over_w;  // Table 5.3; Table 5.4 [-]
  };
  constexpr Thesis kThesis[] = {{1, 1.0, 0.005}, {7, 1.5, 0.13}, {19, 3.8, 0.06}, {37, 7.0, 0.11}};
  std::vector<std::vector<std::string>> rows;
  double one = 0.0;
  for (const Thesis& t : kThesis) {
    const std::string run = "BM_DieBundle/" + std::to_string(t.fibres) + "/100/0/iterations:1";
    for (const Json& b : bundle) {
      if (b.value("run_name", std::string()) != run) continue;
      const double time = b.value("cpu_time", 0.0);
      if (t.fibres == 1) one = time;
      rows.push_back({std::to_string(t.fibres), Num(time, 3) + " " + b.value("time_unit", ""),
                      one > 0.0 ? Num(time / one, 3) : "n/a", Num(t.normalised_time, 2),
                      Num(100.0 * b.value("VD_over_W", 0.0), 2) + " %",
                      Num(100.0 * t.vd_over_w, 2) + " %",
                      Num(b.value("ratio_over_capstan", 0.0), 4),
                      t.fibres > 1 ? Num(b.value("width_over_height", 0.0), 4) : "-"});
    }
  }
  if (rows.empty()) return "";
  std::string s =
      "## Fibre bundles beside the thesis (Tables 5.3 and 5.4)\n\nFrom bench_bundle: the die "
      "benchmark with the yarn as 1, 7, 19 or 37 fibres in closed hexagonal packing, 30 "
      "elements each, mu = 0.3 on the die and between fibres, pulled 0.1 % in 0.1 s (the "
      "thesis's Section 5.3 set-up; ours normalised by the one-fibre CPU time). The thesis's run "
      "times are ABAQUS's, normalised by its "
      "one-fibre run; its E_VD/E_W came from ABAQUS's contact damping while fibres snagged.\n\n";
  s += MdTable(
      {"fibres", "CPU time", "normalised", "thesis Table 5.3", "E_VD / E_W", "thesis Table 5.4",
       "sum T_out / sum T_in over exp(mu alpha)", "width / height at mid-wrap (1.155 unloaded)"},
      rows);
  return s + "\n";
}

}  // namespace

void WriteSpeedReport(const ReportContext& ctx) {
  const Timer timer;
  std::filesystem::create_directories(ctx.out_dir);
  std::string host, body;
  Json bundle;
  for (const BenchProgram& p : kPrograms) {
    Json results;
    body += RunProgram(ctx, p, &host, &results);
    if (std::string(p.name) == "bench_bundle") bundle = results;
  }
  body += BundleSection(bundle);
  std::string md = ReportHeader(
      ctx, "Speed",
      {"the benchmark programs of bench/ (Google Benchmark), one after another, each on one "
       "core; the benchmark library's context: " +
           host,
       "counters: per_elem_step, per_node_step, per_point [s] are the CPU time per element (node, "
       "material point) and step; the others are each benchmark's own (see its source)",
       "absolute times on this machine kind move 2-3x from one day to the next: a speed claim "
       "is a ratio of two builds run alternately in the same minutes, not a figure of this "
       "page"});
  md += body;
  md += "Report run time: " + Num(timer.Seconds(), 3) + " s.\n";
  WriteReportFile(ctx, "speed.md", md);
}

}  // namespace stitchsim::reports
