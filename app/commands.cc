#include "app/commands.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <set>

#include "app/args.h"
#include "core/base/error.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"
#include "core/solver/modal.h"
#include "core/solver/quasi_static.h"
#include "io/json.h"
#include "io/run_checks.h"
#include "io/run_output.h"
#include "io/scene_reader.h"
#include "verification/check.h"
#include "verification/suite.h"
#include "verification/support/common.h"
#include "verification/time_domain.h"

namespace stitchsim::app {

namespace {

// SIGINT / SIGTERM during a run: the first sets the flag the solver polls every step (and
// restores the default action, so a second signal ends the process at once).
std::atomic<bool> interrupt_requested{false};
std::atomic<int> interrupt_signal{0};

extern "C" void OnInterrupt(int sig) {
  interrupt_signal.store(sig);
  interrupt_requested.store(true);
  std::signal(sig, SIG_DFL);
}

// Installs OnInterrupt for SIGINT and SIGTERM while it lives.
struct InterruptHandlers {
  InterruptHandlers() {
    std::signal(SIGINT, OnInterrupt);
    std::signal(SIGTERM, OnInterrupt);
  }
  ~InterruptHandlers() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
  }
  InterruptHandlers(const InterruptHandlers&) = delete;
  InterruptHandlers& operator=(const InterruptHandlers&) = delete;
};

}  // namespace

int Verify(const Args& args) {
  if (WantsHelp(args)) {
    std::puts(
        "usage: stitchsim verify [--case NAME]... [--json FILE] [--out DIR] [--list]\n"
        "Runs the default verification suite (or the named cases) and prints one row per check:\n"
        "case, quantity, expected (oracle or cited value), got, relative error, tolerance,\n"
        "wall time [s], kind, PASS/FAIL/INFO. The kind says what the tolerance rests on:\n"
        "oracle (derived from an error estimate of that quantity), criterion (a threshold the\n"
        "thesis or a requirement sets), bound (a regression bound), info (no tolerance).\n"
        "--json writes the rows as a JSON array of objects with keys case, quantity, expected,\n"
        "got, rel_error, tolerance, pass, informational, kind, basis (a criterion's source,\n"
        "what a bound bounds), estimate (the error estimate of an oracle row: its tolerance\n"
        "is 3 x it, or equal to it when it is a strict bound; 0 for an exact count; null for\n"
        "the other kinds; a passing oracle row without one fails), wall_s. --out DIR keeps\n"
        "the curves some cases compute (foam: the disc's engineering stress-strain, CSV) in\n"
        "DIR (the environment variable STITCHSIM_VERIFY_OUT does the same). A case whose run\n"
        "stops with an error fails as a row of its own.\n"
        "The --json file and the --out folder are checked for writing before any case runs.\n"
        "Exit code 1 when any check fails, 3 when an output cannot be written.");
    return kOk;
  }
  const ParsedArgs p = Parse(args, {"--case", "--json", "--out"}, {"--list"}, false);
  if (p.flags.count("--list")) {
    for (const VerificationCase& c : DefaultSuite())
      std::printf("%-16s %s\n", c.name.c_str(), c.summary.c_str());
    return kOk;
  }
  const std::vector<std::string> only = p.All("--case");
  const std::string json = p.Last("--json");
  if (!json.empty()) CheckWritableFile(json, "--json");
  if (const std::string out = p.Last("--out"); !out.empty()) {
    CheckWritableDir(out, "--out");
    setenv("STITCHSIM_VERIFY_OUT", out.c_str(), 1);  // read by the cases that write curves
  }
  for (const std::string& name : only) {
    bool found = false;
    for (const VerificationCase& c : DefaultSuite()) found = found || c.name == name;
    if (!found) {
      std::string known;
      for (const VerificationCase& c : DefaultSuite()) known += " " + c.name;
      throw UsageError{"unknown case '" + name + "'; cases:" + known};
    }
  }
  std::vector<CheckRow> rows = RunCases(
      only,
      [](const std::string& name) {
        std::fprintf(stderr, "stitchsim verify: %s ...\n", name.c_str());
      },
      [](const std::string& name, const std::string& what) {
        std::fprintf(stderr, "stitchsim verify: %s stopped: %s\n", name.c_str(), what.c_str());
      });
  RequireEstimates(rows);
  std::fputs(FormatTable(rows).c_str(), stdout);
  if (!json.empty()) WriteFileAtomic(json, RowsToJson(rows));
  if (cases::CaseOutputFailed()) {
    std::fprintf(stderr, "stitchsim verify: a file for --out could not be written (above)\n");
    return kBadInput;
  }
  for (const CheckRow& r : rows)
    if (!r.pass) return kFailed;
  return kOk;
}

int Modes(const Args& args) {
  if (WantsHelp(args)) {
    std::puts(
        "usage: stitchsim modes SCENE [--count K] [--explicit] [--json FILE]\n"
        "Small-vibration modes about the scene's prestressed initial state (tangent stiffness\n"
        "with material and geometric parts, lumped mass, constrained DOFs removed). Prints the\n"
        "first K (default 10) distinct transverse frequencies [Hz]; a degenerate pair (two\n"
        "transverse directions) counts once.\n"
        "--explicit  also measures each from an explicit run of the first chain started in the\n"
        "            exact discrete mode shape (6 periods, probe at the first antinode, GSL FFT\n"
        "            refined by a least-squares fit)\n"
        "--json      writes {scene, dofs, transverse_hz: [...], explicit_hz: [...]}.");
    return kOk;
  }
  const ParsedArgs p = Parse(args, {"--count", "--json"}, {"--explicit"}, true);
  const bool explicit_runs = p.flags.count("--explicit") > 0;
  const std::string scene_path = p.positional, json = p.Last("--json");
  if (!json.empty()) CheckWritableFile(json, "--json");
  int count = 10;
  if (p.values.count("--count")) {
    const std::string v = p.Last("--count");
    char* end = nullptr;
    const long c = std::strtol(v.c_str(), &end, 10);
    if (end == v.c_str() || *end != '\0' || c < 1 || c > 1000000)
      throw UsageError{"--count " + v + ": must be an integer >= 1"};
    count = static_cast<int>(c);
  }
  SceneSpec scene = ExpandBundles(ReadScene(scene_path));
  if (!scene.solids.empty())
    throw stitchsim::Error(scene_path +
                           ": modes covers truss chains only; this scene has an "
                           "[[axisym_solid]] (run it with `stitchsim run`)");
  scene.initial.clear();
  const Model model = BuildModel(scene);
  const ModalResult m = ComputeModes(model);
  std::printf("scene %s: %d free DOFs in %d independent blocks\n", scene.name.c_str(), m.num_dofs,
              m.num_blocks);
  const int shown = std::min<int>(count, static_cast<int>(m.transverse_frequencies.size()));
  std::vector<double> explicit_hz;
  std::printf("%4s  %18s%s\n", "n", "modal_Hz", explicit_runs ? "         explicit_Hz" : "");
  for (int k = 0; k < shown; ++k) {
    std::printf("%4d  %18.10g", k + 1, m.transverse_frequencies[k]);
    if (explicit_runs) {
      explicit_hz.push_back(ExplicitModeFrequency(scene, k + 1, m.transverse_frequencies[k]).fit);
      std::printf("  %18.10g", explicit_hz.back());
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  if (!json.empty()) {
    Json j = {{"scene", scene.name}, {"dofs", m.num_dofs}};
    j["transverse_hz"] = Json::array();
    for (int k = 0; k < shown; ++k) j["transverse_hz"].push_back(m.transverse_frequencies[k]);
    j["explicit_hz"] = explicit_hz;
    WriteFileAtomic(json, DumpJson(j) + "\n");
  }
  return kOk;
}

int Run(const Args& args) {
  if (WantsHelp(args)) {
    std::puts(
        "usage: stitchsim run SCENE --out DIR [--threads N] [--quiet]\n"
        "Explicit central-difference run of the scene. Writes into DIR:\n"
        "  history.csv   time [s], energies [J], balance error, reactions [N], probe u [m], v "
        "[m/s],\n"
        "                contact forces [N], a moving surface's travel [m] and the forces from\n"
        "                the energy balance dE_W/dy, dE_FD/dy, dE_I/dy [N], deleted elements\n"
        "  summary.json  status, increments, added mass, final energies, balance errors,\n"
        "                the integrator's energy uncertainty, quasi-static ratios\n"
        "  chain.pvd + vtk/chain_*.vtp   chain snapshots for ParaView\n"
        "  solid.pvd + vtk/solid_*.vtu   axisymmetric solid snapshots (r-z quads, p, q, state)\n"
        "--threads N: threads of the step (default the scene's [solver] threads, else every\n"
        "hardware thread); the results are the same bit for bit for any N.\n"
        "A progress line goes to stderr every 2 s (not with --quiet). Exit code 1 when the run\n"
        "stopped early (unstable, non-finite, an inverted element that cannot be deleted) or\n"
        "ended with its energy balance error above the guard (beyond the integrator's own\n"
        "energy uncertainty and that of contact onsets, summary.json integrator_energy_J and\n"
        "contact_onset_energy_J); the outputs written stay valid.\n"
        "SIGINT or SIGTERM (Ctrl-C, kill) ends the run at the current step: that step is\n"
        "written to history.csv and the VTK series, summary.json says status \"interrupted\",\n"
        "and the exit code is 130 (SIGINT) or 143 (SIGTERM); a second signal kills at once.");
    return kOk;
  }
  const ParsedArgs p = Parse(args, {"--out", "--threads"}, {"--quiet"}, true);
  const std::string scene_path = p.positional, out = p.Last("--out");
  const bool quiet = p.flags.count("--quiet") > 0;
  if (out.empty()) throw UsageError{"--out DIR is required"};
  CheckWritableDir(out, "--out");
  const SceneSpec scene = ExpandBundles(ReadScene(scene_path));
  CheckModelFits(scene, scene_path);
  PreparedRun run = PrepareRun(scene);
  Model& model = run.model;
  const MassScalingReport& mass = run.mass;
  ExplicitSettings& settings = run.settings;
  CheckRunLength(model, settings, scene_path);
  if (const std::string t = p.Last("--threads"); !t.empty()) {
    char* end = nullptr;
    const long n = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end != '\0' || n < 0 || n > 1024)
      throw UsageError{"--threads " + t +
                       ": must be an integer in 0 .. 1024 (0 = every hardware "
                       "thread)"};
    settings.threads = static_cast<int>(n);
  }
  if (!quiet)
    settings.progress = [](const std::string& s) { std::fprintf(stderr, "  %s\n", s.c_str()); };
  settings.stop = &interrupt_requested;
  ExplicitSolver solver(model, settings);
  RunOutput output(out, model, scene);
  solver.AddObserver([&](const StepInfo& s) { output.Observe(s); });
  const InterruptHandlers handlers;
  const RunResult r = solver.Run();
  output.Finish(r, mass);
  for (const std::string& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::printf("scene %s: %s after %ld steps, t = %.6e s (dt %.4e .. %.4e s, critical %s)\n",
              scene.name.c_str(), ToString(r.status), r.steps, r.end_time, r.dt_min, r.dt_max,
              r.critical_element.c_str());
  std::printf("mass %.6e kg, added by scaling %.6e kg (%.3g %%)\n", mass.mass_after,
              mass.added_mass, 100.0 * mass.added_fraction);
  const EnergyLedger& L = r.ledger;
  std::printf(
      "energy [J]: internal %.6e  kinetic %.6e  viscous %.6e  frictional %.6e  contact %.6e  "
      "artificial %.6e  external work %.6e\n",
      L.internal, L.kinetic, L.viscous, L.frictional, L.contact, L.artificial, L.external_work);
  long deleted = 0;
  for (const AxisymQuadGroup& g : model.axisym) deleted += g.num_deleted();
  for (const HexGroup& g : model.hex) deleted += g.num_deleted();
  if (deleted > 0)
    std::printf("deleted elements %ld, eroded energy %.6e J (inside internal)\n", deleted,
                L.eroded);
  std::printf(
      "balance error: final %.3e, max %.3e of the largest energy %.6e J; the "
      "integrator's own energy uncertainty %.3e of it, the contact onsets' %.3e\n",
      L.relative_error(), r.max_relative_error, L.largest,
      L.largest > 0.0 ? r.integrator_energy / L.largest : 0.0,
      L.largest > 0.0 ? r.contact_onset_energy / L.largest : 0.0);
  // The thesis's quasi-static criteria (Section 5.3.2).
  if (r.status == RunStatus::kCompleted) {
    for (const QuasiStaticCheck& q : QuasiStaticChecks(r))
      std::printf("quasi-static %-13s = %9.3e (limit %.3g)  %s\n", q.name.c_str(), q.value, q.limit,
                  q.pass ? "PASS" : "WARN");
  } else {
    std::printf("quasi-static checks: not assessed (the run did not complete: %s)\n",
                ToString(r.status));
  }
  std::printf("wall %.3f s on %d thread%s; outputs in %s\n", r.wall_seconds, r.threads,
              r.threads == 1 ? "" : "s", out.c_str());
  if (r.status != RunStatus::kCompleted) {
    std::fprintf(stderr, "stitchsim run: %s\n", r.message.c_str());
    if (r.status == RunStatus::kInterrupted) return 128 + interrupt_signal.load();
    return kFailed;
  }
  return kOk;
}

}  // namespace stitchsim::app
