// Telling the kinds of input file apart (io/file_kinds.hpp), and each loader naming the kind of a
// file given where another is expected.
#include "hexapod/io/file_kinds.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/metrology_csv.hpp"
#include "hexapod/io/problem_loader.hpp"
#include "hexapod/io/requirements_loader.hpp"
#include "support/input_errors.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::file_kinds_test {
namespace {

std::string shipped(const std::string& path) {
  return support::read_file(std::string(HEXAPOD_SOURCE_DIR) + "/" + path);
}

const std::string kDesign = "configs/decam-configuration-2.yaml";
const std::string kRequirements = "configs/requirements/decam-rfi.yaml";
const std::string kProblem = "problems/decam-min-force.yaml";
const std::string kMetrology = "tests/bad_inputs/metrology/huge_reading.csv";

TEST(FileKindsTest, TheShippedFilesAreOfTheirKind) {
  EXPECT_EQ(yaml_kind_of(yaml_top_level_keys(shipped(kDesign))), FileKind::kDesign);
  EXPECT_EQ(yaml_kind_of(yaml_top_level_keys(shipped(kRequirements))), FileKind::kRequirements);
  EXPECT_EQ(yaml_kind_of(yaml_top_level_keys(shipped(kProblem))), FileKind::kProblem);
  EXPECT_EQ(metrology_header_line(shipped(kMetrology)), 1);
  EXPECT_EQ(metrology_header_line(shipped(kDesign)), std::nullopt);
}

TEST(FileKindsTest, AmbiguousOrUnknownKeysAreOfNoKind) {
  // name and source are keys of a design and of a requirement set.
  EXPECT_EQ(yaml_kind_of({"name", "source"}), std::nullopt);
  EXPECT_EQ(yaml_kind_of({"name", "geometry", "colour"}), std::nullopt);
  EXPECT_EQ(yaml_kind_of({}), std::nullopt);
  EXPECT_EQ(yaml_kind_of({"name", "solver"}), FileKind::kProblem);
}

TEST(FileKindsTest, TopLevelKeysAndTheMetrologyHeader) {
  EXPECT_EQ(yaml_top_level_keys("# c\nname: x\ngeometry:\n  type: rings\nlegs: {}\nnot a key\n"),
            (std::vector<std::string>{"name", "geometry", "legs"}));
  EXPECT_EQ(metrology_header_line("\xEF\xBB\xBF# data\n\n\"pose_id\", x_mm ,y_mm,z_mm\n1,2,3,4\n"),
            3);
  // Two known names are not yet a header; other CSV is not metrology.
  EXPECT_EQ(metrology_header_line("x_mm,y_mm\n"), std::nullopt);
  EXPECT_EQ(metrology_header_line("a,b,c,d\n"), std::nullopt);
}

TEST(FileKindsTest, EachLoaderNamesAFileOfAnotherKind) {
  const std::string design = shipped(kDesign), requirements = shipped(kRequirements),
                    problem = shipped(kProblem), metrology = shipped(kMetrology);
  EXPECT_EQ(support::input_error_of([&] { load_design_text(metrology, "m.csv"); }),
            "m.csv:1: this looks like a metrology CSV, not a design: give it to `calibrate` as "
            "DATA");
  EXPECT_EQ(support::input_error_of([&] { load_design_text(requirements, "r.yaml"); }),
            "r.yaml:8:1: this looks like a requirement set, not a design: give it to `check "
            "--requirements` (or as `requirements:` in a problem)");
  EXPECT_EQ(support::input_error_of([&] { load_design_text(problem, "p.yaml"); }),
            "p.yaml:8:1: this looks like a problem, not a design: give it to `optimize`");
  EXPECT_EQ(support::input_error_of([&] { load_requirements_text(design, "d.yaml"); }),
            "d.yaml:6:1: this looks like a design, not a requirement set: give it as the CONFIG "
            "of `analyze`, `check` or `calibrate` (or as `design:` in a problem)");
  EXPECT_EQ(support::input_error_of([&] { load_requirements_text(metrology, "m.csv"); }),
            "m.csv:1: this looks like a metrology CSV, not a requirement set: give it to "
            "`calibrate` as DATA");
  EXPECT_EQ(support::input_error_of([&] { load_problem_text(design, "d.yaml", ""); }),
            "d.yaml:5:1: this looks like a design, not a problem: give it as the CONFIG of "
            "`analyze`, `check` or `calibrate` (or as `design:` in a problem)");
  EXPECT_EQ(support::input_error_of([&] { read_metrology_text(design, "d.yaml"); }),
            "d.yaml:4: this looks like a design, not a metrology CSV: give it as the CONFIG of "
            "`analyze`, `check` or `calibrate` (or as `design:` in a problem)");
  EXPECT_EQ(support::input_error_of([&] { read_metrology_text(requirements, "r.yaml"); }),
            "r.yaml:6: this looks like a requirement set, not a metrology CSV: give it to `check "
            "--requirements` (or as `requirements:` in a problem)");
}

TEST(FileKindsTest, AKeyOfNoOtherKindIsAnUnknownKey) {
  // A typo is not another kind of file: the usual message with its did-you-mean.
  const std::string message =
      support::input_error_of([] { load_design_text("name: x\ngeometri: {}\n", "d.yaml"); });
  EXPECT_TRUE(message.starts_with("d.yaml:2:1: geometri: unknown key, did you mean 'geometry'?"))
      << message;
}

}  // namespace
}  // namespace hexapod::io::file_kinds_test
