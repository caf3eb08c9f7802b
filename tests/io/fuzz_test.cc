// A seeded fuzz test of the input path: the shipped scenes and foam files, mutated (a number
// replaced by an extreme or a non-number, a line deleted or repeated, the file cut short,
// random bytes inserted, a key renamed, a string emptied), read, checked as `stitchsim run`
// checks them, built and run for a few steps. Each must either run, with finite energies or a
// run status that says it stopped, or be refused with an Error (the program's exit 3): never
// another exception (exit 4), never a crash, never a hang (ctest's timeout).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/elements/axisymmetric/mesh.h"
#include "core/materials/crushable_foam.h"
#include "core/model/bundle.h"
#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "core/solver/mass_scaling.h"
#include "io/material_reader.h"
#include "io/run_checks.h"
#include "io/scene_reader.h"
#include "verification/suite.h"

namespace stitchsim {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string Join(const std::vector<std::string>& lines) {
  std::string s;
  for (const std::string& l : lines) s += l + "\n";
  return s;
}

// One to three mutations of the text; what was done in *how.
std::string Mutate(const std::string& text, std::mt19937& rng, std::string* how) {
  static const char* kNumbers[] = {"0",    "-1",     "1e300",      "-1e300", "nan", "inf",
                                   "-inf", "1e-300", "2147483648", "-0.0",   "0.5", "3"};
  static const char* kKeys[] = {"elements", "duration_s", "radius_mm", "friction",
                                "node_set", "prestrain",  "name",      "material_file"};
  std::vector<std::string> lines = Lines(text);
  auto pick = [&](std::size_t n) {
    return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
  };
  const int count = 1 + static_cast<int>(pick(3));
  for (int k = 0; k < count && !lines.empty(); ++k) {
    const std::size_t i = pick(lines.size());
    std::string& line = lines[i];
    switch (pick(7)) {
      case 0: {  // a number replaced
        const std::size_t at = line.find_first_of("0123456789", line.find('=') + 1);
        if (line.find('=') == std::string::npos || at == std::string::npos) break;
        std::size_t end = line.find_first_not_of("0123456789.eE+-", at);
        if (end == std::string::npos) end = line.size();
        const char* v = kNumbers[pick(std::size(kNumbers))];
        line = line.substr(0, at) + v + line.substr(end);
        *how += " number@" + std::to_string(i + 1) + "=" + v;
        break;
      }
      case 1:
        lines.erase(lines.begin() + static_cast<long>(i));
        *how += " delete@" + std::to_string(i + 1);
        break;
      case 2:
        lines.insert(lines.begin() + static_cast<long>(i), std::string(line));
        *how += " repeat@" + std::to_string(i + 1);
        break;
      case 3: {
        std::string all = Join(lines);
        all.resize(pick(all.size() + 1));
        *how += " cut@" + std::to_string(all.size());
        return all;
      }
      case 4: {
        const std::size_t at = pick(line.size() + 1);
        std::string bytes;
        for (std::size_t b = 0, n = 1 + pick(8); b < n; ++b) bytes += static_cast<char>(pick(256));
        line.insert(at, bytes);
        *how += " bytes@" + std::to_string(i + 1);
        break;
      }
      case 5: {
        const std::size_t eq = line.find('=');
        if (eq == std::string::npos) break;
        line = std::string(kKeys[pick(std::size(kKeys))]) + " " + line.substr(eq);
        *how += " key@" + std::to_string(i + 1);
        break;
      }
      default: {
        const std::size_t q = line.find('"');
        const std::size_t q2 = q == std::string::npos ? q : line.find('"', q + 1);
        if (q2 == std::string::npos) break;
        line = line.substr(0, q + 1) + line.substr(q2);
        *how += " empty-string@" + std::to_string(i + 1);
        break;
      }
    }
  }
  return Join(lines);
}

// How the cases ended, for the test's summary.
struct Tally {
  int refused = 0, ran = 0, stopped = 0;
};

// Runs `make` (which builds a model and its settings and runs it) and sorts the outcome: "" when
// it ran with finite energies (or a status that says it stopped) or was refused with an Error
// (the program's exit 3), else what went wrong.
template <class Make>
std::string Outcome(Make make, Tally* t) {
  try {
    const RunResult r = make();
    ++(r.status == RunStatus::kCompleted || r.status == RunStatus::kStepLimit ? t->ran
                                                                              : t->stopped);
    if (!r.ledger.finite() && r.status != RunStatus::kNonFinite && r.status != RunStatus::kUnstable)
      return std::string("non-finite energies with status ") + ToString(r.status);
  } catch (const Error&) {
    ++t->refused;
  } catch (const std::exception& e) {
    return std::string("an exception other than Error (exit 4): ") + e.what();
  }
  return "";
}

// Reads, checks, builds and runs the scene text for at most `steps` steps.
std::string TryScene(const std::string& text, const std::string& path, long steps, Tally* t) {
  return Outcome(
      [&] {
        const SceneSpec scene = ExpandBundles(ParseScene(text, path));
        CheckModelFits(scene, path);
        Model model = BuildModel(scene);
        ApplyMassScaling(model, scene.mass_scaling);
        ExplicitSettings settings = scene.solver;
        settings.output_interval = settings.duration / 10.0;
        CheckRunLength(model, settings, path);
        settings.max_steps = steps;
        return ExplicitSolver(model, settings).Run();
      },
      t);
}

// Reads the foam text and, when it is accepted, compresses one element of it for a few steps.
std::string TryFoam(const std::string& text, const std::string& path, Tally* t) {
  return Outcome(
      [&] {
        const FoamMaterialFile f = ParseFoamMaterial(text, path);
        Model m;
        AxisymMeshSpec spec;
        spec.r_outer = 1e-3;
        spec.height = 1e-3;
        AddAxisymMesh(m, spec, std::make_shared<CrushableFoam>(f.parameters));
        m.Fix("foam.bottom", 1);
        m.Prescribe("foam.top", 1, -0.5e-3, {AmplitudeShape::kLinear, 0.0, 1e-3});
        m.AssembleMass();
        ExplicitSettings es;
        es.duration = 1e-3;
        es.max_steps = 200;
        return ExplicitSolver(m, es).Run();
      },
      t);
}

TEST(Fuzz, MutatedScenesAndFoamsRunOrAreRefused) {
  std::vector<fs::path> scenes, foams;
  for (const auto& e : fs::directory_iterator(fs::path(DataPath("scenes"))))
    if (e.path().extension() == ".toml") scenes.push_back(e.path());
  for (const auto& e : fs::directory_iterator(fs::path(DataPath("foam"))))
    if (e.path().extension() == ".toml") foams.push_back(e.path());
  std::sort(scenes.begin(), scenes.end());
  std::sort(foams.begin(), foams.end());
  ASSERT_GE(scenes.size(), 5u);
  ASSERT_GE(foams.size(), 2u);
  std::mt19937 rng(20261222);
  int ran = 0;
  Tally tally;
  for (int k = 0; k < 2000; ++k) {
    const bool foam = k % 5 == 4;
    const fs::path& file = foam ? foams[k % foams.size()] : scenes[k % scenes.size()];
    std::string how;
    const std::string text = Mutate(Slurp(file), rng, &how);
    const std::string problem =
        foam ? TryFoam(text, file.string(), &tally) : TryScene(text, file.string(), 30, &tally);
    EXPECT_EQ(problem, "") << "mutation " << k << " of " << file.filename() << ":" << how;
    ++ran;
  }
  EXPECT_EQ(ran, 2000);
  std::printf("fuzz: 2000 mutated inputs: %d refused with an error, %d ran, %d stopped early\n",
              tally.refused, tally.ran, tally.stopped);
  // The run path must be exercised, not only the reader's refusals.
  EXPECT_GE(tally.ran, 400);
}

}  // namespace
}  // namespace stitchsim
