// stitchsim report: the generated reports (verification/reports/).
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <string>
#include <thread>

#include "app/args.h"
#include "app/commands.h"
#include "core/base/error.h"
#include "io/json.h"
#include "verification/reports/reports.h"
#include "verification/reports/stability.h"

#if !defined(STITCHSIM_SOURCE_DIR) || !defined(STITCHSIM_BENCH_DIR)
#error "STITCHSIM_SOURCE_DIR and STITCHSIM_BENCH_DIR must be defined by the build"
#endif

namespace stitchsim::app {

namespace {

constexpr const char* kHelp =
    "usage: stitchsim report verification|speed|convergence|mass-scaling|speed-vs-error|\n"
    "                        stability|all\n"
    "                        [--out DIR] [--jobs N] [--vibration-steps N] [--quick]\n"
    "                        [--allow-dirty]\n"
    "Runs a study and writes DIR/NAME.md (tables, the settings, the commit and the machine),\n"
    "DIR/NAME*.csv and DIR/NAME*.png (matplotlib through /usr/bin/python3; a missing PNG is\n"
    "stated in the report). DIR defaults to reports. A progress line per run goes to stderr.\n"
    "  verification    the rows of `stitchsim verify`, case by case, with a summary by kind\n"
    "                  (verification.md) and the rows as JSON (verification.json)\n"
    "  speed           every benchmark program of bench/ (Google Benchmark, one core): the\n"
    "                  medians with their counters (speed.md, speed_<program>.json)\n"
    "  stability       the hard cases (time step above the limit, slack and zero-tension\n"
    "                  strings, snap-back, steel on foam, mu = 1 helix, mass scaling x100+,\n"
    "                  free vibration over --vibration-steps (default 1e7) steps, an inverted\n"
    "                  foam element, a needle at 50 m/s), each with its expected outcome\n"
    "  convergence     element length: string frequencies, capstan ratio and T(theta),\n"
    "                  needle peak force, F(29.5 mm) and the curve F(d), and the needle\n"
    "                  force for four element formulations of the foam on three meshes\n"
    "  mass-scaling    the needle Table 6.5 study and the die benchmark against the factor\n"
    "  speed-vs-error  wall time against error per scene (string, die, bundle, disc, needle)\n"
    "                  and knob, the Pareto front, the cheapest setting for 1 % and 5 %\n"
    "  all             all six\n"
    "--jobs N runs N independent runs at once (default: the hardware cores).\n"
    "--quick cuts every sweep to its first settings and halves the needle meshes (the free\n"
    "  vibration to 1e5 steps, verification to its first two cases, speed to each program's\n"
    "  first benchmark): a test that each report is made, in a minute or two; its header\n"
    "  says so, and its numbers are not the study's.\n"
    "A report names the commit that made it, so a source tree with uncommitted changes is\n"
    "refused (exit 3); --allow-dirty makes it anyway and stamps it as belonging to no commit.\n"
    "Exit codes: 0 written, every stability outcome as expected and every verification row\n"
    "passed, 1 an outcome not as expected or a row failed (the report says which), 2 bad\n"
    "command line, 3 a dirty or unknown source tree without --allow-dirty.";

reports::ReportContext Context(const Args& args, const ParsedArgs& p) {
  reports::ReportContext c;
  c.command = "stitchsim report";
  for (const std::string& a : args) c.command += " " + a;
  const Provenance prov = CurrentProvenance();
  c.commit = prov.commit;
  c.machine = prov.machine;
  c.date = prov.date;
  c.bench_dir = STITCHSIM_BENCH_DIR;
  c.quick = p.flags.count("--quick") > 0;
  const int cores = static_cast<int>(std::thread::hardware_concurrency());
  c.out_dir = p.Last("--out").empty() ? "reports" : p.Last("--out");
  c.jobs = cores > 0 ? cores : 1;
  if (!p.Last("--jobs").empty()) {
    char* end = nullptr;
    const long j = std::strtol(p.Last("--jobs").c_str(), &end, 10);
    if (*end != '\0' || j < 1 || j > 1024)
      throw UsageError{"--jobs: '" + p.Last("--jobs") + "' is not a count in 1 .. 1024"};
    c.jobs = static_cast<int>(j);
  }
  const bool dirty =
      c.commit == "unknown" ||
      (c.commit.size() >= 6 && c.commit.compare(c.commit.size() - 6, 6, "-dirty") == 0);
  if (dirty && !p.flags.count("--allow-dirty"))
    throw Error{
        c.commit == "unknown"
            ? std::string("the source tree's commit is unknown (no git, or not a checkout): a "
                          "report must name the commit that made it; pass --allow-dirty to make "
                          "it anyway, stamped as belonging to no commit")
            : "the source tree has uncommitted changes (commit " + c.commit +
                  "; see git status): a report must name the commit that made it; commit "
                  "first, or pass --allow-dirty to make it anyway, stamped as belonging to no "
                  "commit"};
  c.dirty = dirty;
  CheckWritableDir(c.out_dir, "--out");
  c.progress = [](const std::string& line) { std::fprintf(stderr, "report: %s\n", line.c_str()); };
  return c;
}

}  // namespace

int Report(const Args& args) {
  if (WantsHelp(args)) {
    std::puts(kHelp);
    return kOk;
  }
  if (args.empty() || args[0].empty() || args[0][0] == '-')
    throw UsageError{
        "no report named (verification, speed, convergence, mass-scaling, speed-vs-error, "
        "stability, "
        "all)"};
  const std::string name = args[0];
  const Args rest(args.begin() + 1, args.end());
  const ParsedArgs p =
      Parse(rest, {"--out", "--jobs", "--vibration-steps"}, {"--quick", "--allow-dirty"}, false);
  const bool all = name == "all";
  if (!all && name != "verification" && name != "speed" && name != "stability" &&
      name != "convergence" && name != "mass-scaling" && name != "speed-vs-error")
    throw UsageError{
        "unknown report '" + name +
        "' (verification, speed, convergence, mass-scaling, speed-vs-error, stability, all)"};
  long vibration_steps = p.flags.count("--quick") ? 100000 : 10000000;
  if (!p.Last("--vibration-steps").empty()) {
    char* end = nullptr;
    vibration_steps = std::strtol(p.Last("--vibration-steps").c_str(), &end, 10);
    if (*end != '\0' || vibration_steps < 1)
      throw UsageError{"--vibration-steps: '" + p.Last("--vibration-steps") +
                       "' is not a positive count"};
  }
  const reports::ReportContext ctx = Context(args, p);
  bool ok = true;
  if (all || name == "verification") ok = reports::WriteVerificationReport(ctx) && ok;
  if (all || name == "speed") reports::WriteSpeedReport(ctx);
  if (all || name == "stability") ok = reports::WriteStabilityReport(ctx, vibration_steps) && ok;
  if (all || name == "convergence") reports::WriteConvergenceReport(ctx);
  if (all || name == "mass-scaling") reports::WriteMassScalingReport(ctx);
  if (all || name == "speed-vs-error") reports::WriteSpeedVsErrorReport(ctx);
  return ok ? kOk : kFailed;
}

}  // namespace stitchsim::app
