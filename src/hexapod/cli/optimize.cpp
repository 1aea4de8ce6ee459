// hexapod optimize PROBLEM: search a design (its rings or its joints) for the best value of the
// problem's objective under its constraints (design/optimization.hpp), re-evaluate the optimum
// exactly and check it against the requirement set. Progress on stderr; the table of start against
// optimum, the check and the verdict on stdout (io/optimize_report.hpp), or with --json the result
// as JSON (io/optimize_json.hpp); --set KEY=VALUE overrides the starting design the problem names.
// results/<problem>/ (or --out; missing parents are made) gets the optimized design,
// history.csv, optimize.txt, optimize.json and report.md with the convergence figure, or for a
// Pareto sweep pareto.csv, pareto.json, its figure and one design per point
// (io/optimize_results.hpp). Exit
// status 0 when the optimum is converged, feasible and passes the check, 1 otherwise, 2 on bad
// input.
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "hexapod/analysis/errors.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/design/optimization.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/input_limits.hpp"
#include "hexapod/io/optimize_json.hpp"
#include "hexapod/io/optimize_report.hpp"
#include "hexapod/io/optimize_results.hpp"
#include "hexapod/io/output_dir.hpp"
#include "hexapod/io/problem_loader.hpp"

namespace hexapod::cli {
namespace {

struct OptimizeCliOptions {
  std::string problem;
  std::string solver;  // empty: the problem's
  std::optional<int> starts, threads;
  std::optional<std::uint64_t> seed;
  std::vector<std::string> overrides;  // --set on the starting design
  OutputOptions output;                // empty dir: results/<problem file stem>
  bool quiet = false;
  bool json = false;
  bool verbose = false;
};

// Every iteration of the first five, then every tenth (NLopt counts evaluations as iterations).
DesignProgressCallback progress_printer(const OptimizationInput& input, bool quiet, bool verbose) {
  if (quiet) return {};
  return [&input, verbose](const DesignProgress& p) {
    if (p.solver.iteration > 5 && p.solver.iteration % 10 != 0) return;
    std::cerr << io::progress_line(input, p, verbose) << "\n";
  };
}

int run_optimize(const OptimizeCliOptions& options) {
  std::vector<io::Override> overrides;
  for (const std::string& text : options.overrides) overrides.push_back(io::parse_override(text));
  const io::LoadedProblem problem = io::load_problem_file(options.problem, overrides);
  OptimizationInput input{problem.spec, problem.solver, problem.design, problem.requirements};
  if (!options.solver.empty()) {
    Algorithm a;
    if (!algorithm_from_name(options.solver, &a))
      throw io::InputError("--solver " + options.solver +
                           ": not an algorithm (ipopt, slsqp, mma, cobyla, bobyqa, isres)");
    input.solver.algorithm = a;
  }
  if (options.starts) input.solver.starts = *options.starts;
  if (options.threads) input.solver.threads = *options.threads;
  if (options.seed) input.solver.seed = *options.seed;
  // The provenance's overrides: the --set overrides, then the solver options that replace the
  // problem file's, each as given.
  std::vector<std::string> changes = options.overrides;
  if (!options.solver.empty()) changes.push_back("--solver " + options.solver);
  if (options.starts) changes.push_back("--starts " + std::to_string(*options.starts));
  if (options.threads) changes.push_back("--threads " + std::to_string(*options.threads));
  if (options.seed) changes.push_back("--seed " + std::to_string(*options.seed));
  const io::OptimizeContext context{problem.spec.name,
                                    problem.path,
                                    problem.design_path,
                                    problem.requirements_path,
                                    this_run(problem.inputs, changes),
                                    options.verbose};
  const std::string out_dir =
      options.output.dir.empty()
          ? "results/" + std::filesystem::path(options.problem).stem().string()
          : options.output.dir;
  io::OutputDirectory dir(out_dir, options.output.force);  // before the search: refused early
  const DesignProgressCallback progress = progress_printer(input, options.quiet, options.verbose);
  const auto finish = [&](const std::string& text, const std::string& json, bool success) {
    dir.commit();
    std::cout << (options.json ? json : text);
    std::cerr << "hexapod: wrote " << out_dir << "/\n";
    return success ? 0 : 1;
  };
  try {
    if (input.spec.pareto) {
      const std::vector<ParetoPoint> points = pareto_sweep(input, progress);
      const std::string text = io::pareto_text(input, points, context);
      const std::string json = io::pareto_json(problem, input, points, context).dump(2) + "\n";
      io::write_pareto_results(dir, problem, input, points, context, text);
      dir.write("pareto.json", json);
      bool all = true;
      for (const ParetoPoint& p : points) all = all && p.result.success();
      return finish(text, json, all);
    }
    const OptimizationResult result = optimize(input, progress);
    const std::string text = io::optimize_text(input, result, context);
    const std::string json = io::optimize_json(problem, input, result, context).dump(2) + "\n";
    io::write_optimize_results(dir, problem, input, result, context, text);
    dir.write("optimize.json", json);
    return finish(text, json, result.success());
  } catch (const InfeasibleStart& e) {
    throw io::InputError(problem.path + ": " + io::infeasible_start_text(input, e));
  } catch (const std::invalid_argument& e) {
    throw io::InputError(problem.path + ": " + e.what());
  } catch (const DesignError& e) {
    throw io::InputError(problem.path + ": " + e.what());
  }
}

}  // namespace

void setup_optimize(CLI::App& app, Command* command) {
  auto options = std::make_shared<OptimizeCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "optimize",
      "Optimize a design (its rings or its joints) for a problem file (problems/*.yaml): the "
      "objective under the "
      "constraints drawn from its requirements, with exact gradients; then the optimum is "
      "re-evaluated and checked. Exit status 0 when it converged, is feasible and passes the "
      "check, 1 otherwise, 2 on bad input.\nExample: hexapod optimize "
      "problems/decam-min-force.yaml "
      "--out results/decam-min-force");
  sub->add_option("problem", options->problem, "problem file (YAML)")->required();
  sub->add_option("--solver", options->solver,
                  "override the problem's algorithm: ipopt, slsqp, mma, cobyla, bobyqa, isres");
  sub->add_option("--starts", options->starts, "override the number of starts (multistart)")
      ->check(CLI::Range(1, io::kMaxStarts));
  sub->add_option("--seed", options->seed, "override the multistart seed");
  sub->add_option("--threads", options->threads, "threads for the starts (0: all cores)")
      ->check(CLI::Range(0, io::kMaxThreads));
  sub->add_option("--set", options->overrides,
                  "override a value of the starting design the problem names, e.g. --set "
                  "payload.mass=600kg (repeatable; as analyze's --set)");
  sub->add_flag("--quiet", options->quiet, "no progress on stderr");
  sub->add_flag("--json", options->json, "print the result as JSON instead of the table");
  sub->add_flag("--verbose", options->verbose,
                "add the solver's words: its status, the best start, the violated constraints in "
                "its names and scaling, the start of each progress line");
  add_output_options(*sub, options->output,
                     "design.yaml, history.csv, optimize.txt, optimize.json, report.md and the "
                     "convergence figure (default: results/<problem file name>, made with its "
                     "parents)");
  sub->callback([options, command] { *command = [options] { return run_optimize(*options); }; });
}

}  // namespace hexapod::cli
