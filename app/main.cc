// stitchsim: the command line. Thin by design: parse, dispatch, print.
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include "app/commands.h"
#include "core/base/error.h"

namespace {

constexpr const char* kUsageText =
    "stitchsim: explicit dynamics of yarns (truss chains), axisymmetric foams and rigid\n"
    "needles, with analytical oracles\n"
    "\n"
    "usage: stitchsim <command> [options]\n"
    "\n"
    "commands:\n"
    "  verify [--case NAME] [--json FILE] [--out DIR] [--list]\n"
    "                     run the verification suite and print one row per check\n"
    "  modes SCENE [--count K] [--json FILE]\n"
    "                     transverse natural frequencies of a scene's chains [Hz]\n"
    "  run SCENE --out DIR [--quiet]\n"
    "                     explicit dynamic run: history.csv, summary.json, VTK (ParaView)\n"
    "  calibrate --data FILE --fit law [--law sharp|blunt] [--out DIR]\n"
    "                     fit the needle laws to a force curve (Ceres): reports/calibration.md\n"
    "  report convergence|mass-scaling|speed-vs-error|stability|all [--out DIR] [--jobs N]\n"
    "                     generated studies with tables and plots: reports/NAME.md\n"
    "  help, --help       this text; `stitchsim <command> --help` for one command\n"
    "\n"
    "Units are SI (m, kg, s, N, Pa, J) in every output; scene keys name their unit.\n"
    "exit codes: 0 ok, 1 a check failed or a run stopped early, 2 bad command line,\n"
    "            3 bad input file or setting or an unwritable output, 4 internal error,\n"
    "            130 / 143 a run ended by SIGINT / SIGTERM\n";

// A message for the terminal: printable ASCII, newlines and tabs as they are, any other byte
// (from a command-line argument, say) as \xNN, so raw bytes never reach the terminal.
std::string Printable(const std::string& s) {
  std::string out;
  for (const unsigned char c : s) {
    if ((c >= 0x20 && c < 0x7f) || c == '\n' || c == '\t') {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace stitchsim::app;
  if (argc < 2) {
    std::fputs(kUsageText, stderr);
    return kUsage;
  }
  const std::string cmd = argv[1];
  Args args(argv + 2, argv + argc);
  try {
    if (cmd == "help" || cmd == "--help" || cmd == "-h") {
      std::fputs(kUsageText, stdout);
      return kOk;
    }
    if (cmd == "verify") return Verify(args);
    if (cmd == "modes") return Modes(args);
    if (cmd == "run") return Run(args);
    if (cmd == "calibrate") return Calibrate(args);
    if (cmd == "report") return Report(args);
    std::fprintf(stderr, "stitchsim: unknown command '%s'\n\n%s", Printable(cmd).c_str(),
                 kUsageText);
    return kUsage;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "stitchsim %s: %s (see stitchsim %s --help)\n", cmd.c_str(),
                 Printable(e.message).c_str(), cmd.c_str());
    return kUsage;
  } catch (const stitchsim::Error& e) {
    std::fprintf(stderr, "stitchsim %s: error: %s\n", cmd.c_str(), Printable(e.what()).c_str());
    return kBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stitchsim %s: internal error: %s\n", cmd.c_str(),
                 Printable(e.what()).c_str());
    return kInternal;
  }
}
