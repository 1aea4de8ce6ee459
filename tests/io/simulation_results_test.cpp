// Tests of io/simulation_results.hpp: the settings in words, the summary, and the directory's
// data.csv (the measurements, read back to the CSV's precision) and truth.yaml (the as-built
// design, loaded back), both led by the same comments; in the target form also targets.yaml (the
// survey, read back) and the frames' truth in every header.
#include "hexapod/io/simulation_results.hpp"

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "hexapod/core/rotation.hpp"
#include "hexapod/core/units.hpp"
#include "hexapod/io/builtin_inputs.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/target_csv.hpp"
#include "hexapod/io/target_survey.hpp"
#include "hexapod/io/yaml_document.hpp"
#include "support/results_dir.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::simulation_results_test {
namespace {

// data.csv holds 15 significant digits (readings of ~0.7 m to 1e-12 m); truth.yaml joints to 1 pm.
constexpr double kWrittenReading = 1e-12;  // m
constexpr double kWrittenJoint = 1e-11;    // m

SimulationSettings settings() {
  SimulationSettings s;
  s.seed = 3;
  s.pose_seed = 4;
  s.translation = "20 mm";
  s.rotation = "1 deg";
  s.joint_error = "0.5 mm";
  s.offset_error = "1 mm";
  s.gain_error = "0";
  s.noise = "1 um";
  s.position_noise = "0 um";
  s.angle_noise = "0 arcsec";
  return s;
}

TEST(SimulationResults, SettingsInWords) {
  EXPECT_EQ(
      simulation_settings_text(settings()),
      "seed 3, pose seed 4; poses in +-20 mm and +-1 deg about the motion plate; joint errors "
      "0.5 mm, offset errors 1 mm, gain errors 0 (1 sigma); noise 1 um on readings, 0 um and "
      "0 arcsec on poses");
  SimulationSettings at = settings();
  at.pose_seed.reset();
  at.at = "plan/poses.csv";
  EXPECT_EQ(simulation_settings_text(at).rfind("seed 3; the poses of plan/poses.csv; joint", 0), 0u)
      << simulation_settings_text(at);
  SimulationSettings framed = settings();
  framed.metrology_frame = "12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 deg, 0.5 deg";
  EXPECT_EQ(simulation_settings_text(framed),
            simulation_settings_text(settings()) +
                "; poses in the metrology frame 12 mm, -5 mm, 30 mm, 0.2 deg, -0.1 deg, 0.5 deg");
  SimulationSettings targets = settings();
  targets.targets = 4;
  targets.base_targets = 3;
  targets.target_noise = "10 um";
  targets.tracker_frame = "2 m, 0 m, 0 m, 0 deg, 0 deg, 30 deg";
  EXPECT_EQ(simulation_settings_text(targets),
            "seed 3, pose seed 4; poses in +-20 mm and +-1 deg about the motion plate; joint "
            "errors 0.5 mm, offset errors 1 mm, gain errors 0 (1 sigma); noise 1 um on readings; "
            "4 targets on the motion plate's circle, 3 base targets, noise 10 um per coordinate; "
            "tracker frame 2 m, 0 m, 0 m, 0 deg, 0 deg, 30 deg");
}

TEST(SimulationResults, TheTargetFormWritesTheTargetsAndTheFramesTruth) {
  const Design nominal = load_design_text(kDefaultDesignText, "built-in", {});
  SimulationOptions o;
  o.poses = 7;
  o.targets = 4;
  o.base_targets = 3;
  o.base_T_tracker = {tip_tilt_twist(0.0, 0.0, 30 * units::kDeg), Vec3<double>(2.0, 0, 0)};
  const SimulatedMetrology sim = simulate_metrology(nominal, o);
  SimulationSettings s = settings();
  s.targets = 4;
  s.base_targets = 3;
  s.target_noise = "10 um";
  s.tracker_frame = "2 m, 0 m, 0 m, 0 deg, 0 deg, 30 deg";
  const SimulationContext context{"built-in default", std::string(kDefaultDesignText), s,
                                  run_provenance({"hexapod", "simulate-metrology"})};
  const std::filesystem::path dir = support::fresh_results_dir("simulation-targets");
  {
    OutputDirectory out(dir, false);
    write_simulation_results(out, nominal, sim, context);
    out.commit();
  }
  EXPECT_EQ(support::file_names(dir),
            (std::set<std::string>{"data.csv", "targets.yaml", "truth.yaml"}));
  const std::string frames =
      "# frames (truth; x, y, z, rx, ry, rz with R = Rx Ry Rz): base_T_tracker 2000 mm, 0 mm, 0 "
      "mm, 0 deg, 0 deg, 30 deg\n";
  for (const char* file : {"data.csv", "targets.yaml", "truth.yaml"})
    EXPECT_NE(support::read_file((dir / file).string()).find(frames), std::string::npos) << file;
  const TargetData data = read_target_text(support::read_file((dir / "data.csv").string()), "d");
  ASSERT_EQ(data.rows.size(), 7u);
  EXPECT_EQ(data.platform_targets, 4);
  EXPECT_EQ(data.base_targets, 3);
  for (std::size_t k = 0; k < data.rows.size(); ++k) {
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(data.measurements[k].readings[i], sim.target_measurements[k].readings[i],
                  kWrittenReading);
    for (int j = 0; j < 4; ++j)
      EXPECT_LT((*data.measurements[k].platform_tracker[j] -
                 *sim.target_measurements[k].platform_tracker[j])
                    .norm(),
                kWrittenReading * 10);  // 15 digits of ~2 m
  }
  const TargetSurvey survey =
      read_survey_text(support::read_file((dir / "targets.yaml").string()), "targets.yaml");
  ASSERT_EQ(survey.platform.size(), 4u);
  ASSERT_EQ(survey.base.size(), 3u);
  for (int j = 0; j < 4; ++j)
    EXPECT_LT((survey.platform[j] - sim.survey.platform[j]).norm(), kWrittenJoint);
  EXPECT_NE(simulation_summary(nominal, sim, context, "out").find("out/targets.yaml"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(SimulationResults, TheDirectoryHoldsTheDataAndTheTruth) {
  const Design nominal = load_design_text(kDefaultDesignText, "built-in", {});
  SimulationOptions o;
  o.poses = 12;
  const SimulatedMetrology sim = simulate_metrology(nominal, o);
  const SimulationContext context{"built-in default", std::string(kDefaultDesignText), settings(),
                                  run_provenance({"hexapod", "simulate-metrology"})};
  const std::filesystem::path dir = support::fresh_results_dir("simulation-results");
  {
    OutputDirectory out(dir, false);
    write_simulation_results(out, nominal, sim, context);
    out.commit();
  }
  EXPECT_EQ(support::file_names(dir), (std::set<std::string>{"data.csv", "truth.yaml"}));
  const std::string csv = support::read_file((dir / "data.csv").string());
  const std::string header = "# Simulated by hexapod simulate-metrology from built-in default\n# " +
                             simulation_settings_text(context.settings) + "\n";
  EXPECT_EQ(csv.rfind(header, 0), 0u) << csv.substr(0, 300);
  // Then the provenance, in data.csv and in truth.yaml.
  EXPECT_EQ(csv.find("# command: hexapod simulate-metrology\n"), header.size()) << csv;
  EXPECT_NE(support::read_file((dir / "truth.yaml").string())
                .find("# command: hexapod simulate-metrology\n"),
            std::string::npos);
  const MetrologyData data = read_metrology_text(csv, "data.csv");
  ASSERT_EQ(data.rows.size(), 12u);
  for (std::size_t n = 0; n < data.rows.size(); ++n) {
    EXPECT_EQ(data.rows[n].pose_id, "P" + std::to_string(n + 1));
    for (int i = 0; i < kLegs; ++i)
      EXPECT_NEAR(data.rows[n].readings[i], sim.measurements[n].readings[i], kWrittenReading);
  }
  const Design truth = load_design_file((dir / "truth.yaml").string());
  EXPECT_EQ(truth.name, nominal.name + " as built (simulated)");
  for (int i = 0; i < kLegs; ++i)
    EXPECT_LT((truth.geometry.a_base[i] - sim.truth.a_base[i]).norm(), kWrittenJoint);
  // The settings continue on indented lines: the summary fits 100 columns.
  EXPECT_EQ(simulation_summary(nominal, sim, context, "out"),
            "hexapod simulate-metrology: 12 poses of " + nominal.name +
                " as built (simulated), seed 3, pose\n"
                "  seed 4; poses in +-20 mm and +-1 deg about the motion plate; joint errors 0.5 "
                "mm, offset\n"
                "  errors 1 mm, gain errors 0 (1 sigma); noise 1 um on readings, 0 um and 0 arcsec "
                "on poses\n"
                "wrote out/data.csv (the measurements) and out/truth.yaml (the as-built design)\n");
  std::filesystem::remove_all(dir);
}

// A design whose readings are motor revolutions: data.csv gives them in rev and truth.yaml keeps
// the unit, with the drawn gains in mm/rev.
TEST(SimulationResults, ReadingsAndGainsInTheDesignsUnit) {
  const std::string start = std::string(kDefaultDesignText) +
                            "readings:\n  unit: rev\n  offset: 600 mm\n  gain: 75.69 mm/rev\n";
  const Design nominal = load_design_text(start, "rev.yaml", {});
  SimulationOptions o;
  o.poses = 12;
  o.gain_error = 1e-3;
  const SimulatedMetrology sim = simulate_metrology(nominal, o);
  EXPECT_EQ(sim.truth_readings.unit, ReadingUnit::kRevolution);
  const SimulationContext context{"rev.yaml", start, settings(), {}};
  const std::filesystem::path dir = support::fresh_results_dir("simulation-results-rev");
  {
    OutputDirectory out(dir, false);
    write_simulation_results(out, nominal, sim, context);
    out.commit();
  }
  const MetrologyData data =
      read_metrology_text(support::read_file((dir / "data.csv").string()), "data.csv");
  EXPECT_EQ(data.reading_column.name, "L1_rev");
  for (std::size_t n = 0; n < data.rows.size(); ++n)
    for (int i = 0; i < kLegs; ++i)  // 15 significant digits of about 1.3 rev
      EXPECT_NEAR(data.rows[n].readings[i], sim.measurements[n].readings[i], 1e-13);
  const std::string yaml = support::read_file((dir / "truth.yaml").string());
  EXPECT_NE(yaml.find(" mm/rev"), std::string::npos) << yaml;
  const Design truth = load_design_file((dir / "truth.yaml").string());
  EXPECT_EQ(truth.readings.unit, ReadingUnit::kRevolution);
  for (int i = 0; i < kLegs; ++i) {
    // 12 significant digits in mm/rev.
    EXPECT_NEAR(truth.readings.gain[i], sim.truth_readings.gain[i], 1e-11 * 75.69e-3);
    EXPECT_NE(truth.readings.gain[i], nominal.readings.gain[i]) << "drawn";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hexapod::io::simulation_results_test
