// The bound on YAML aliases (io/yaml_aliases.hpp), and every YAML loader protected by it.
#include "hexapod/io/yaml_aliases.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/problem_loader.hpp"
#include "hexapod/io/requirements_loader.hpp"
#include "support/input_errors.hpp"
#include "support/run_command.hpp"

namespace hexapod::io::yaml_aliases_test {
namespace {

// "a: &a [x, ..., x]" (`items` scalars: the anchor stands for items + 1 nodes) and
// "b: [*a, ..., *a]" (`aliases` of it).
std::string repeated(int items, int aliases) {
  std::string text = "a: &a [x";
  for (int i = 1; i < items; ++i) text += ", x";
  text += "]\nb: [*a";
  for (int i = 1; i < aliases; ++i) text += ", *a";
  return text + "]\n";
}

// Ten levels of nine aliases of the level below: 9^10 nodes in a few hundred bytes.
std::string billion_laughs() {
  std::string text = "name: bomb\nl0: &l0 [lol]\n";
  for (int level = 1; level <= 10; ++level) {
    text += "l" + std::to_string(level) + ": &l" + std::to_string(level) + " [";
    for (int i = 0; i < 9; ++i) text += (i ? ", *l" : "*l") + std::to_string(level - 1);
    text += "]\n";
  }
  return text;
}

TEST(YamlAliasesTest, RepeatingUpToTheLimitIsAccepted) {
  // 100 aliases of a 100-node anchor repeat exactly kMaxAliasNodes nodes.
  static_assert(kMaxAliasNodes == 100 * 100);
  EXPECT_NO_THROW(check_aliases(repeated(99, 100), "f.yaml"));
  EXPECT_EQ(support::input_error_of([] { check_aliases(repeated(99, 101), "f.yaml"); }),
            "f.yaml:2:" + std::to_string(5 + 100 * 4) +
                ": too many aliases: with *a here they repeat more than 10000 nodes, the most a "
                "YAML input may repeat");
}

TEST(YamlAliasesTest, ABillionLaughsStopsAtOnceAtItsLine) {
  const auto start = std::chrono::steady_clock::now();
  const std::string message =
      support::input_error_of([] { check_aliases(billion_laughs(), "bomb.yaml"); });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(message.starts_with("bomb.yaml:6:")) << message;
  EXPECT_NE(message.find("too many aliases"), std::string::npos) << message;
  EXPECT_LT(seconds, 0.1);  // one pass over 400 bytes
}

TEST(YamlAliasesTest, ANodeThatContainsItselfIsAnError) {
  EXPECT_EQ(support::input_error_of([] { check_aliases("a: &a [1, *a]\n", "f.yaml"); }),
            "f.yaml:1:11: *a is inside the node of its own anchor: a node cannot contain itself");
  EXPECT_EQ(support::input_error_of([] { check_aliases("a: &m\n  b: *m\n", "f.yaml"); }),
            "f.yaml:2:6: *m is inside the node of its own anchor: a node cannot contain itself");
}

TEST(YamlAliasesTest, EveryLoaderIsProtected) {
  const std::string bomb = billion_laughs();
  for (const std::string& message :
       {support::input_error_of([&] { load_design_text(bomb, "d.yaml"); }),
        support::input_error_of([&] { load_requirements_text(bomb, "r.yaml"); }),
        support::input_error_of([&] { load_problem_text(bomb, "p.yaml", ""); })})
    EXPECT_NE(message.find(":6:"), std::string::npos) << message;
  EXPECT_NE(
      support::input_error_of([&] { load_design_text(bomb, "d.yaml"); }).find("too many aliases"),
      std::string::npos);
}

TEST(YamlAliasesTest, ARequirementSetMayReuseAValueThroughAnAlias) {
  std::string text =
      support::read_file(std::string(HEXAPOD_SOURCE_DIR) + "/configs/requirements/decam-rfi.yaml");
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"  x: 25 um", "  x: &lateral 25 um"},
        {"  y: 25 um", "  y: *lateral"}}) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
  }
  const Requirements r = load_requirements_text(text, "r.yaml");
  ASSERT_TRUE(r.tolerances.has_value());
  EXPECT_EQ(r.tolerances->half_width[1], r.tolerances->half_width[0]);
  EXPECT_DOUBLE_EQ(*r.tolerances->half_width[1], 25e-6);
}

}  // namespace
}  // namespace hexapod::io::yaml_aliases_test
