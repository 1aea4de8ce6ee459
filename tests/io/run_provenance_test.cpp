// The provenance record's four wordings: the terminal header (short hashes, the built-in default
// named as built in with how to give an edited copy, every line within 100 columns), the "# "
// comment lines (and the comment header of written files), the Markdown section and the JSON
// object, each with every input, override, the version and the revision.
#include "hexapod/io/run_provenance.hpp"

#include <gtest/gtest.h>

#include "hexapod/io/sha256.hpp"
#include "support/text_lines.hpp"

namespace hexapod::io::run_provenance_test {
namespace {

RunProvenance example() {
  RunProvenance p = run_provenance({"hexapod", "check", "--set", "payload.mass=4500 kg"});
  p.inputs = {file_input("design", "configs/x.yaml", "name: x\n"),
              built_in_input("requirements", "configs/requirements/decam-rfi.yaml", "rfi",
                             "--requirements")};
  p.overrides = {"payload.mass=4500 kg"};
  return p;
}

TEST(RunProvenance, RecordsTheHashOfTheBytesAndTheBuild) {
  const RunProvenance p = example();
  EXPECT_EQ(p.inputs[0].sha256, sha256_hex("name: x\n"));
  EXPECT_FALSE(p.inputs[0].built_in);
  EXPECT_EQ(p.inputs[1].path, "built-in: configs/requirements/decam-rfi.yaml");
  EXPECT_TRUE(p.inputs[1].built_in);
  EXPECT_EQ(p.version, HEXAPOD_VERSION);
  EXPECT_FALSE(p.revision.empty());
}

TEST(RunProvenance, TextHeaderIsShortAndSaysWhatIsBuiltIn) {
  const RunProvenance p = example();
  const std::string text = provenance_text(p, "  ");
  const std::string short_hash = sha256_hex("name: x\n").substr(0, kShortHashDigits);
  EXPECT_NE(text.find("  design: configs/x.yaml (sha256 " + short_hash + ")\n"), std::string::npos)
      << text;
  EXPECT_EQ(text.find(sha256_hex("name: x\n")), std::string::npos) << "the full hash: " << text;
  EXPECT_NE(text.find("requirements: built-in copy of configs/requirements/decam-rfi.yaml"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("hexapod check --requirements configs/requirements/decam-rfi.yaml"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("  overrides: --set 'payload.mass=4500 kg'\n"), std::string::npos) << text;
  EXPECT_NE(text.find("  hexapod " + p.version + ", revision " + p.revision + "\n"),
            std::string::npos)
      << text;
  for (const std::string& line : support::lines_of(text)) EXPECT_LE(line.size(), 100u) << line;
}

TEST(RunProvenance, CommentLinesCarryFullHashesAndTheCommand) {
  const std::vector<std::string> lines = with_provenance({"Written by a test"}, example());
  ASSERT_GE(lines.size(), 5u);
  EXPECT_EQ(lines[0], "Written by a test");
  EXPECT_EQ(lines[1], "command: hexapod check --set 'payload.mass=4500 kg'");
  EXPECT_EQ(lines[2], "design: configs/x.yaml sha256 " + sha256_hex("name: x\n"));
  EXPECT_EQ(lines[3], "requirements: built-in: configs/requirements/decam-rfi.yaml sha256 " +
                          sha256_hex("rfi"));
  EXPECT_EQ(lines[4], "overrides: --set 'payload.mass=4500 kg'");
  EXPECT_EQ(provenance_comment_block(example()).rfind("# command: hexapod check", 0), 0u);
}

TEST(RunProvenance, CommentHeaderGivesEachLineOfEachComment) {
  EXPECT_EQ(comment_header({}), "");
  EXPECT_EQ(comment_header({"one", "two\n\nthree"}), "# one\n# two\n#\n# three\n");
  EXPECT_EQ(comment_header({""}), "");  // an empty comment has no line
}

TEST(RunProvenance, MarkdownSection) {
  const std::string md = provenance_markdown(example());
  EXPECT_EQ(md.rfind("## Computed from\n\n", 0), 0u) << md;
  EXPECT_NE(md.find("- design: `configs/x.yaml`, sha256 `" + sha256_hex("name: x\n") + "`"),
            std::string::npos)
      << md;
}

TEST(RunProvenance, Json) {
  const RunProvenance p = example();
  const nlohmann::json j = provenance_json(p);
  EXPECT_EQ(j["command"], nlohmann::json(p.command));
  ASSERT_EQ(j["inputs"].size(), 2u);
  EXPECT_EQ(j["inputs"][0]["path"], "configs/x.yaml");
  EXPECT_EQ(j["inputs"][0]["sha256"], sha256_hex("name: x\n"));
  EXPECT_EQ(j["inputs"][0]["built_in"], false);
  EXPECT_EQ(j["inputs"][1]["built_in"], true);
  EXPECT_EQ(j["overrides"], nlohmann::json::array({"payload.mass=4500 kg"}));
  EXPECT_EQ(j["version"], p.version);
  EXPECT_EQ(j["revision"], p.revision);
}

}  // namespace
}  // namespace hexapod::io::run_provenance_test
