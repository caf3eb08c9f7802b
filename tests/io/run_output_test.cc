#include "io/run_output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/model/scene.h"
#include "core/solver/explicit_solver.h"
#include "tests/core/test_models.h"

namespace stitchsim {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct StringRun {
  SceneSpec scene;
  Model model;
  RunResult result;
  fs::path dir;
};

StringRun RunString(double safety, const std::string& tag) {
  StringRun r;
  r.scene = testing::StringScene(20, 1e-3);
  r.scene.initial.push_back(testing::SineDisplacement(1, 1e-4));
  r.scene.solver.duration = 2e-4;
  r.scene.solver.safety_factor = safety;
  r.scene.output.probes = {"yarn.10"};
  r.scene.output.vtk_frames = 4;
  r.model = BuildModel(r.scene);
  r.dir = fs::path(::testing::TempDir()) / ("stitchsim_run_output_" + tag);
  fs::remove_all(r.dir);
  ExplicitSettings s = r.scene.solver;
  s.output_interval = 1e-5;
  ExplicitSolver solver(r.model, s);
  RunOutput out(r.dir.string(), r.model, r.scene);
  solver.AddObserver([&](const StepInfo& i) { out.Observe(i); });
  r.result = solver.Run();
  out.Finish(r.result, MassScalingReport{});
  return r;
}

TEST(RunOutput, WritesHistorySummaryAndParaViewFiles) {
  const StringRun r = RunString(0.9, "ok");
  ASSERT_EQ(r.result.status, RunStatus::kCompleted);
  const std::string history = Slurp(r.dir / "history.csv");
  std::istringstream lines(history);
  std::string header, line;
  std::getline(lines, header);
  EXPECT_NE(header.find("time_s,step,dt_s,E_internal_J"), std::string::npos);
  EXPECT_NE(header.find("R_yarn.start.x_N"), std::string::npos);
  EXPECT_NE(header.find("yarn.10[10]_uy_m"), std::string::npos);
  int count = 0;
  const auto columns = std::count(header.begin(), header.end(), ',');
  while (std::getline(lines, line)) {
    ++count;
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), columns);
  }
  EXPECT_GE(count, 20);  // t = 0, every 1e-5 s over 2e-4 s, and the last step
  const std::string summary = Slurp(r.dir / "summary.json");
  EXPECT_NE(summary.find("\"status\":\"completed\""), std::string::npos);
  EXPECT_NE(summary.find("\"added_kg\""), std::string::npos);
  const std::string pvd = Slurp(r.dir / "chain.pvd");
  EXPECT_NE(pvd.find("vtk/chain_000004.vtp"), std::string::npos);
  const std::string vtp = Slurp(r.dir / "vtk" / "chain_000000.vtp");
  EXPECT_NE(vtp.find("NumberOfPoints=\"21\" NumberOfLines=\"20\""), std::string::npos);
  EXPECT_NE(vtp.find("axial_force_N"), std::string::npos);
}

TEST(RunOutput, ARunIntoAUsedFolderRemovesTheEarlierRunsFilesOnly) {
  const fs::path dir = fs::path(::testing::TempDir()) / "stitchsim_run_output_used_folder";
  fs::remove_all(dir);
  fs::create_directories(dir / "vtk");
  for (const char* f : {"vtk/chain_000099.vtp", "vtk/solid_000003.vtu", "solid.pvd",
                        "summary.json.tmp", "notes.txt", "vtk/mine.vtp"})
    std::ofstream(dir / f) << "x";
  StringRun r = RunString(0.9, "reuse");  // writes into its own folder; run again into dir:
  RunOutput out(dir.string(), r.model, r.scene);
  EXPECT_FALSE(fs::exists(dir / "vtk/chain_000099.vtp"));
  EXPECT_FALSE(fs::exists(dir / "vtk/solid_000003.vtu"));
  EXPECT_FALSE(fs::exists(dir / "solid.pvd"));
  EXPECT_FALSE(fs::exists(dir / "summary.json.tmp"));
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_TRUE(fs::exists(dir / "vtk/mine.vtp"));
  EXPECT_TRUE(fs::exists(dir / "history.csv"));  // the new run's
}

TEST(RunOutput, AnUnstableRunLeavesValidFilesAndSaysWhy) {
  const StringRun r = RunString(1.3, "unstable");
  ASSERT_EQ(r.result.status, RunStatus::kUnstable);
  const std::string summary = Slurp(r.dir / "summary.json");
  EXPECT_NE(summary.find("\"status\":\"unstable\""), std::string::npos);
  EXPECT_NE(summary.find("energy balance error grew past the guard"), std::string::npos);
  const std::string history = Slurp(r.dir / "history.csv");
  ASSERT_FALSE(history.empty());
  EXPECT_EQ(history.back(), '\n');  // only complete lines
  EXPECT_FALSE(fs::exists(r.dir / "summary.json.tmp"));
}

}  // namespace
}  // namespace stitchsim
