// `hexapod optimize` end to end: a shipped problem converges, prints start against
// optimum with units and the check, and writes results whose design.yaml `check` accepts
// unchanged; a run that cannot converge exits 1 and says so; bad problems and an infeasible start
// for a local solver exit 2 with nothing written; an existing output directory is kept.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/run_command.hpp"

namespace hexapod::support::optimize_cli_test {
namespace {

namespace fs = std::filesystem;

const std::string kSource = HEXAPOD_SOURCE_DIR;
const std::string kMinForce = kSource + "/problems/decam-min-force.yaml";

fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("hexapod-optimize-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  return dir;
}

TEST(OptimizeCli, MinForceConvergesAndItsDesignPassesCheck) {
  const fs::path dir = fresh_dir("min-force");
  const CommandResult r = run_hexapod("optimize " + kMinForce + " --out " + dir.string());
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  // Progress on stderr, by the metric's name; the solver's words only with --verbose.
  EXPECT_NE(r.err.find("iteration 1: max_force_per_weight 0.5825"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("FTOL_REACHED"), std::string::npos) << r.out;
  EXPECT_EQ(r.err.find("objective 1"), std::string::npos) << r.err;
  for (const char* text : {"motion_ring_radius", " mm ", " deg ", "max_force_per_weight",
                           "objective", "first_mode", " Hz", "resolution.theta_x", "OPTIMAL:"})
    EXPECT_NE(r.out.find(text), std::string::npos) << text;
  // No value is "nan" (the file paths, which the header names, may hold those letters).
  std::string values = r.out;
  for (std::size_t at = values.find(kSource); at != std::string::npos; at = values.find(kSource))
    values.erase(at, kSource.size());
  EXPECT_EQ(values.find("nan"), std::string::npos);
  for (const char* file : {"design.yaml", "history.csv", "optimize.txt", "report.md"})
    EXPECT_TRUE(fs::exists(dir / file)) << file;
  // With gnuplot: the convergence and the layout of the optimum over the start's, in report.md.
  if (std::system("gnuplot --version >/dev/null 2>&1") == 0) {
    const std::string report = read_file(dir / "report.md");
    for (const std::string stem : {"convergence", "figure-1", "figure-2"}) {
      for (const char* ext : {".png", ".svg", ".gp"})
        EXPECT_GT(fs::file_size(dir / (stem + ext)), 1000u) << stem << ext;
      EXPECT_NE(report.find("](" + stem + ".png)"), std::string::npos) << stem;
    }
    EXPECT_NE(report.find("the start design faint and dashed"), std::string::npos);
  }
  // The provenance comment lines, then the header row.
  const std::string history = read_file(dir / "history.csv");
  EXPECT_EQ(history.rfind("# command: ", 0), 0u) << history.substr(0, 200);
  EXPECT_NE(history.find("\nstart,iteration,objective,max_violation\n"), std::string::npos);
  EXPECT_EQ(read_file(dir / "design.yaml")
                .rfind("# Optimized by hexapod optimize " + kMinForce + " (optimal: ", 0),
            0u);
  const CommandResult check = run_hexapod("check " + (dir / "design.yaml").string());
  EXPECT_EQ(check.status, 0) << check.err << check.out;
  EXPECT_NE(check.out.find("PASS:"), std::string::npos);
  const CommandResult analyze = run_hexapod("analyze " + (dir / "design.yaml").string());
  EXPECT_EQ(analyze.status, 0) << analyze.err;

  // The directory exists now: kept unless --force.
  const CommandResult again = run_hexapod("optimize " + kMinForce + " --out " + dir.string());
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("--force"), std::string::npos) << again.err;
  fs::remove_all(dir);
}

// --set overrides the starting design, --json prints the result that optimize.json holds, and
// the default results/<problem> is made with results/ when it is missing.
TEST(OptimizeCli, SetAndJsonAndTheDefaultDirectory) {
  const fs::path work = fresh_dir("default-dir");
  fs::create_directories(work);
  const CommandResult r =
      run_hexapod("optimize " + kMinForce + " --quiet --json --set payload.mass=2800kg",
                  "cd " + work.string() + " &&");
  ASSERT_LE(r.status, 1) << r.err << r.out;
  const fs::path dir = work / "results" / "decam-min-force";
  ASSERT_TRUE(fs::exists(dir / "optimize.json")) << r.err;
  EXPECT_EQ(read_file(dir / "optimize.json"), r.out);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j.at("problem").at("design_overrides")[0], "payload.mass=2800kg");
  EXPECT_EQ(j.at("success").get<bool>(), r.status == 0);
  EXPECT_TRUE(j.at("check").is_object());
  const std::string design = read_file(dir / "design.yaml");
  EXPECT_NE(design.find("--set payload.mass=2800kg"), std::string::npos);
  EXPECT_NE(design.find("mass: 2800kg"), std::string::npos) << design;
  const CommandResult bad = run_hexapod("optimize " + kMinForce + " --set payload.mass=600");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--set payload.mass=600"), std::string::npos) << bad.err;
  fs::remove_all(work);
}

TEST(OptimizeCli, ARunThatCannotConvergeExitsOne) {
  const fs::path problem = fs::temp_directory_path() / "hexapod-optimize-short.yaml";
  std::ofstream(problem) << "name: short\n"
                         << "design: " << kSource << "/configs/decam-configuration-2.yaml\n"
                         << "requirements: " << kSource << "/configs/requirements/decam-rfi.yaml\n"
                         << "variables:\n  motion_ring_radius: [450 mm, 700 mm]\n"
                         << "  joint_plane_separation: [350 mm, 650 mm]\n"
                         << "objective:\n  minimize: max_force_per_weight\n"
                         << "constraints: [resolution, load]\n"
                         << "solver:\n  algorithm: slsqp\n  max_evaluations: 2\n";
  const fs::path dir = fresh_dir("short");
  const CommandResult r =
      run_hexapod("optimize " + problem.string() + " --quiet --out " + dir.string());
  EXPECT_EQ(r.status, 1) << r.err << r.out;
  EXPECT_NE(r.out.find("NOT OPTIMAL: best point found;"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("the solver stopped before converging"), std::string::npos) << r.out;
  EXPECT_EQ(read_file(dir / "design.yaml").rfind("# best point found by hexapod optimize ", 0), 0u);
  EXPECT_EQ(r.err, "hexapod: wrote " + dir.string() + "/\n");
  fs::remove_all(dir);
  fs::remove(problem);
}

// A requirement the optimizer cannot meet (the first mode at >= 80 Hz, far above what the ring
// variables reach): the verdict and the written design say what the best point reaches against
// what is required, in Hz, never "optimal" nor the solver's scaled values; --verbose adds them.
TEST(OptimizeCli, AnInfeasibleRequirementIsWordedInItsUnits) {
  const fs::path requirements = fs::temp_directory_path() / "hexapod-optimize-80hz-rfi.yaml";
  std::string rfi = read_file(kSource + "/configs/requirements/decam-rfi.yaml");
  const std::size_t at = rfi.find("min_frequency: 20 Hz");
  ASSERT_NE(at, std::string::npos);
  rfi.replace(at, 20, "min_frequency: 80 Hz");
  std::ofstream(requirements) << rfi;
  const fs::path problem = fs::temp_directory_path() / "hexapod-optimize-80hz.yaml";
  std::ofstream(problem) << "name: min force at 80 Hz\n"
                         << "design: " << kSource << "/configs/decam-configuration-2.yaml\n"
                         << "requirements: " << requirements.string() << "\n"
                         << "variables:\n  motion_ring_radius: [450 mm, 700 mm]\n"
                         << "  joint_plane_separation: [350 mm, 650 mm]\n"
                         << "objective:\n  minimize: max_force_per_weight\n"
                         << "constraints: [load, first_mode]\n"
                         << "solver:\n  algorithm: slsqp\n  starts: 4\n";
  const fs::path dir = fresh_dir("80hz");
  const CommandResult r =
      run_hexapod("optimize " + problem.string() + " --quiet --out " + dir.string());
  EXPECT_EQ(r.status, 1) << r.err << r.out;
  std::string verdict = r.out.substr(r.out.find("NOT OPTIMAL"));  // wrapped: joined again
  std::replace(verdict.begin(), verdict.end(), '\n', ' ');
  EXPECT_NE(verdict.find("NOT feasible: first eigenfrequency is "), std::string::npos) << verdict;
  EXPECT_NE(verdict.find(" Hz, required >= 80.00 Hz: not reached"), std::string::npos) << verdict;
  for (const char* solver_words : {"first_mode[", " - t", "allowed [", "(optimum)"})
    EXPECT_EQ(r.out.find(solver_words), std::string::npos) << solver_words << "\n" << r.out;
  const std::string design = read_file(dir / "design.yaml");
  EXPECT_EQ(design.rfind("# best point found by hexapod optimize " + problem.string() +
                             ", NOT feasible: first eigenfrequency is ",
                         0),
            0u)
      << design.substr(0, 300);
  const CommandResult verbose = run_hexapod("optimize " + problem.string() +
                                            " --quiet --verbose --force --out " + dir.string());
  EXPECT_NE(verbose.out.find("first_mode[mode 1] = "), std::string::npos) << verbose.out;
  EXPECT_NE(verbose.out.find("best start "), std::string::npos) << verbose.out;
  fs::remove_all(dir);
  fs::remove(problem);
  fs::remove(requirements);
}

// No line of optimize's output is wider than 100 columns: a run, and a Pareto sweep.
TEST(OptimizeCli, EveryLineFitsOneHundredColumns) {
  const fs::path dir = fresh_dir("width");
  for (const char* problem : {"decam-min-force", "decam-pareto-step-mode"}) {
    const CommandResult r = run_hexapod("optimize " + kSource + "/problems/" + problem +
                                        ".yaml --quiet --force --out " + dir.string());
    ASSERT_EQ(r.status, 0) << problem << r.err;
    std::istringstream lines(r.out);
    for (std::string line; std::getline(lines, line);)
      EXPECT_LE(line.size(), 100u) << problem << ": " << line;
  }
  fs::remove_all(dir);
}

TEST(OptimizeCli, BadProblemsExitTwoAndWriteNothing) {
  const fs::path dir = fresh_dir("bad");
  // One file per process: test runs side by side must not write each other's problem.
  const fs::path problem =
      fs::temp_directory_path() / ("hexapod-optimize-bad-" + std::to_string(::getpid()) + ".yaml");
  const std::string head = "name: bad\ndesign: " + kSource +
                           "/configs/decam-configuration-2.yaml\nrequirements: " + kSource +
                           "/configs/requirements/decam-rfi.yaml\n";
  const std::string objective = "objective:\n  minimize: max_force_per_weight\n";
  const std::pair<std::string, std::string> cases[] = {
      {head + "variables:\n  motion_ring_radiu: [450 mm, 700 mm]\n" + objective,
       "motion_ring_radius"},
      {head + "variables:\n  motion_ring_radius: [700 mm, 450 mm]\n" + objective, "upper bound"},
      {head + "variables:\n  motion_ring_radius: [450 mm, 700 mm]\nobjective:\n  minimize: force\n",
       "max_force_per_weight"},
      // A start that violates a bound on a metric (35.6 Hz at the start) for a local solver.
      {head + "variables:\n  motion_ring_radius: [450 mm, 700 mm]\n" + objective +
           "constraints:\n  - {metric: first_mode, min: 60 Hz}\nsolver:\n  algorithm: slsqp\n",
       "(first_mode 35.588 Hz, required >= 60.000 Hz), and a local solver (slsqp) from one start "
       "needs a feasible one"},
  };
  for (const auto& [text, fragment] : cases) {
    std::ofstream(problem) << text;
    const CommandResult r = run_hexapod("optimize " + problem.string() + " --out " + dir.string());
    EXPECT_EQ(r.status, 2) << text << r.out;
    EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(problem.string()), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_FALSE(fs::exists(dir));
  }
  const CommandResult missing = run_hexapod("optimize /nonexistent/problem.yaml");
  EXPECT_EQ(missing.status, 2);
  const CommandResult solver = run_hexapod("optimize " + kMinForce + " --solver fastest");
  EXPECT_EQ(solver.status, 2);
  EXPECT_NE(solver.err.find("--solver fastest"), std::string::npos) << solver.err;
  fs::remove(problem);
}

TEST(OptimizeCli, ParetoWritesTheFrontAndADesignPerPoint) {
  const fs::path dir = fresh_dir("pareto");
  const CommandResult r =
      run_hexapod("optimize " + kSource + "/problems/decam-pareto-step-mode.yaml --quiet --out " +
                  dir.string());
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("Pareto sweep"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir / "pareto.csv"));
  EXPECT_TRUE(fs::exists(dir / "pareto-1.yaml"));
  const CommandResult check = run_hexapod("check " + (dir / "pareto-3.yaml").string());
  EXPECT_EQ(check.status, 0) << check.out;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::support::optimize_cli_test
