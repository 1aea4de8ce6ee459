// Tests of io/yaml_document.hpp, the YAML reading every input file shares: key paths, places,
// did-you-mean, duplicate keys, the one-document check, sequence counts and file reading.
#include "hexapod/io/yaml_document.hpp"

#include <gtest/gtest.h>

#include <string>
#include <string_view>
#include <vector>

#include "hexapod/io/input_error.hpp"
#include "support/input_errors.hpp"

namespace hexapod::io::yaml_document_test {
namespace {

constexpr std::string_view kKnown[] = {"alpha", "beta", "gamma"};

YAML::Mark mark_at(int line, int column) {
  YAML::Mark mark;
  mark.line = line;
  mark.column = column;
  return mark;
}

TEST(YamlDocumentTest, UnknownKeyDidYouMeanWithinTwoEdits) {
  EXPECT_EQ(unknown_key_message("alpah", kKnown),
            "unknown key, did you mean 'alpha'? (known keys: alpha, beta, gamma)");
  EXPECT_EQ(unknown_key_message("bet", kKnown),
            "unknown key, did you mean 'beta'? (known keys: alpha, beta, gamma)");
  EXPECT_EQ(unknown_key_message("gamma__", kKnown),
            "unknown key, did you mean 'gamma'? (known keys: alpha, beta, gamma)");
  // Three edits away from every known key: no guess.
  EXPECT_EQ(unknown_key_message("gamma___", kKnown),
            "unknown key (known keys: alpha, beta, gamma)");
  EXPECT_EQ(unknown_key_message("zzz", kKnown), "unknown key (known keys: alpha, beta, gamma)");
}

TEST(YamlDocumentTest, DidYouMeanOnlyForAPlausibleTypo) {
  constexpr std::string_view kColumns[] = {"qw", "qx", "x_mm", "L1_mm", "from", "min"};
  // A swap of neighbours is one edit.
  EXPECT_EQ(did_you_mean("form", kColumns), ", did you mean 'from'?");
  EXPECT_EQ(did_you_mean("mn", kColumns), ", did you mean 'min'?");
  EXPECT_EQ(did_you_mean("x_m", kColumns), ", did you mean 'x_mm'?");
  // Two edits change all of "L1" into "qw": no likely typo of a two-letter name.
  EXPECT_EQ(did_you_mean("L1", kColumns), "");
  EXPECT_EQ(did_you_mean("zz", kColumns), "");
  // A name far longer than any known one is not compared at all.
  EXPECT_EQ(did_you_mean(std::string(100000, 'q'), kColumns), "");
}

TEST(YamlDocumentTest, Join) {
  EXPECT_EQ(join(kKnown), "alpha, beta, gamma");
  EXPECT_EQ(join({}), "");
}

TEST(YamlDocumentTest, Describe) {
  EXPECT_EQ(describe(YAML::Load("612.5 mm")), "'612.5 mm'");
  EXPECT_EQ(describe(YAML::Load("''")), "''");
  EXPECT_EQ(describe(YAML::Load("[1, 2]")), "a sequence");
  EXPECT_EQ(describe(YAML::Load("{a: 1}")), "a mapping");
  EXPECT_EQ(describe(YAML::Load("a:")["a"]), "nothing");
  EXPECT_EQ(describe(YAML::Node()), "nothing");
}

TEST(YamlDocumentTest, ChildAndItemPaths) {
  EXPECT_EQ(child_path("", "geometry"), "geometry");
  EXPECT_EQ(child_path("geometry", "type"), "geometry.type");
  EXPECT_EQ(child_path("a.b[2]", "c"), "a.b[2].c");
  EXPECT_EQ(item_path("angles", 0), "angles[1]");
  EXPECT_EQ(item_path("a.b", 5), "a.b[6]");
  EXPECT_EQ(item_path(item_path("m", 1), 2), "m[2][3]");
}

TEST(YamlDocumentTest, Inside) {
  EXPECT_TRUE(inside("a.b[2]", "a.b"));
  EXPECT_TRUE(inside("a.b[2]", "a"));
  EXPECT_TRUE(inside("a.b", "a.b"));
  EXPECT_TRUE(inside("a.b.c", "a.b"));
  EXPECT_FALSE(inside("a.bc", "a.b"));
  EXPECT_FALSE(inside("a", "a.b"));
  EXPECT_FALSE(inside("b.a", "a"));
}

TEST(YamlDocumentTest, Position) {
  EXPECT_EQ(position("f.yaml", mark_at(0, 0)), "f.yaml:1:1");
  EXPECT_EQ(position("f.yaml", mark_at(2, 4)), "f.yaml:3:5");
  EXPECT_EQ(position("f.yaml", YAML::Mark::null_mark()), "f.yaml");
  EXPECT_EQ(position("f.yaml", YAML::Node("built").Mark()), "f.yaml");  // not from a file
}

TEST(YamlDocumentTest, DuplicateKeyNestedInASequence) {
  const YAML::Node root = YAML::Load(
      "items:\n"
      "  - a: 1\n"
      "  - a: 1\n"
      "    b: 2\n"
      "    a: 3\n");
  const std::optional<DuplicateKey> duplicate = find_duplicate_key(root, "");
  ASSERT_TRUE(duplicate.has_value());
  EXPECT_EQ(duplicate->path, "items[2].a");
  EXPECT_EQ(duplicate->first.line, 2);
  EXPECT_EQ(duplicate->first.column, 4);
  EXPECT_EQ(duplicate->second.line, 4);
  EXPECT_EQ(duplicate->second.column, 4);
  EXPECT_FALSE(find_duplicate_key(YAML::Load("items:\n  - a: 1\n  - a: 2\n"), "").has_value());
  // Below a given path.
  const std::optional<DuplicateKey> below = find_duplicate_key(YAML::Load("[{x: 1, x: 2}]"), "p");
  ASSERT_TRUE(below.has_value());
  EXPECT_EQ(below->path, "p[1].x");
}

YAML::Node load_thing(const std::string& text) {
  return load_mapping_document(text, "f.yaml", FileKind::kProblem);
}

const std::string kProblemKeyList =
    "name, description, design, requirements, parametrization, variables, objective, "
    "constraints, pareto, solver, deflection_measure";

TEST(YamlDocumentTest, LoadMappingDocument) {
  const YAML::Node root = load_thing("name: x\nsolver: 2\n");
  EXPECT_EQ(root["name"].Scalar(), "x");
  EXPECT_EQ(support::input_error_of([] { load_thing(""); }),
            "f.yaml: the problem is empty: expected a mapping with the keys " + kProblemKeyList);
  EXPECT_EQ(support::input_error_of([] { load_thing("# a comment\n"); }),
            "f.yaml: the problem is empty: expected a mapping with the keys " + kProblemKeyList);
  EXPECT_EQ(support::input_error_of([] { load_thing("- 1\n- 2\n"); }),
            "f.yaml:1:1: expected a mapping with the keys " + kProblemKeyList + ", got a sequence");
  EXPECT_EQ(support::input_error_of([] { load_thing("\nhello\n"); }),
            "f.yaml:2:1: expected a mapping with the keys " + kProblemKeyList + ", got 'hello'");
  EXPECT_EQ(support::input_error_of([] { load_thing("name: x\n---\nname: y\n"); }),
            "f.yaml:3:1: a second YAML document: a problem file holds one");
  EXPECT_EQ(support::input_error_of([] { load_thing("name: x\nname: y\n"); }),
            "f.yaml:2:1: name: duplicate key (first given at line 1)");
  EXPECT_TRUE(support::input_error_of([] {
                load_thing("name: [x\n");
              }).starts_with("f.yaml:2:1: YAML syntax error: "));
}

TEST(YamlDocumentTest, DocumentsAndMarkersFoundByTheFuzzers) {
  // yaml-cpp 0.7's LoadAll never returned on a document starting with ',' (tests/fuzz found it).
  EXPECT_EQ(support::input_error_of([] { load_thing(","); }),
            "f.yaml:1:1: YAML syntax error: ',' does not start a YAML node");
  EXPECT_EQ(support::input_error_of([] { load_thing("# c\n  , x\n"); }),
            "f.yaml:2:3: YAML syntax error: ',' does not start a YAML node");
  EXPECT_EQ(support::input_error_of([] { load_thing("name: x\n---\n,\n"); }),
            "f.yaml:3:1: a second YAML document: a problem file holds one");
  // Markers that open the only document, or close it with nothing after, are fine.
  EXPECT_EQ(load_thing("%YAML 1.2\n---\nname: x\n...\n")["name"].Scalar(), "x");
  EXPECT_EQ(load_thing("--- {name: x}\n---\n# nothing\n")["name"].Scalar(), "x");
}

TEST(YamlDocumentTest, LineEndsOfEveryKindAndAByteOrderMark) {
  for (const std::string& text :
       {std::string("name: x\nsolver: 2\n"), std::string("name: x\r\nsolver: 2\r\n"),
        std::string("name: x\rsolver: 2\r"), std::string("\xEF\xBB\xBFname: x\nsolver: 2\n")}) {
    const YAML::Node root = load_thing(text);
    EXPECT_EQ(root["name"].Scalar(), "x");
    EXPECT_EQ(root["solver"].Scalar(), "2");
  }
  // CR-only line ends count lines like any others.
  EXPECT_EQ(support::input_error_of([] { load_thing("name: x\rname: y\r"); }),
            "f.yaml:2:1: name: duplicate key (first given at line 1)");
}

TEST(YamlDocumentTest, AWholeFileReadAsOneScalarIsCutInTheMessage) {
  const std::string message = support::input_error_of([] { load_thing(std::string(100000, 'a')); });
  EXPECT_EQ(message, "f.yaml:1:1: expected a mapping with the keys " + kProblemKeyList + ", got '" +
                         std::string(60, 'a') + "\u2026' (100000 characters)");
}

TEST(YamlDocumentTest, ReadItemsCounts) {
  const std::vector<Override> none;
  const Document doc("f.yaml", none);
  const YAML::Node three = YAML::Load("k: [1 deg, 2 deg, 3 deg]")["k"];
  const Value value{three, {"k", three.Mark()}};
  EXPECT_EQ(support::input_error_of([&] { read_items(doc, value, 2, "angles"); }),
            "f.yaml:1:4: k: expected 2 angles, got 3");
  const YAML::Node scalar = YAML::Load("k: 5 deg")["k"];
  EXPECT_EQ(support::input_error_of([&] {
              read_items(doc, {scalar, {"k", scalar.Mark()}}, 2, "angles");
            }),
            "f.yaml:1:4: k: expected 2 angles in a sequence, got '5 deg'");
  const std::vector<Value> items = read_items(doc, value, 3, "angles");
  ASSERT_EQ(items.size(), 3u);
  EXPECT_EQ(items[2].place.path, "k[3]");
  EXPECT_EQ(items[2].node.Scalar(), "3 deg");
  EXPECT_EQ(items[2].place.mark.column, 18);
}

TEST(YamlDocumentTest, EmptySequenceEntryIsPlacedAtTheSequence) {
  const std::vector<Override> none;
  const Document doc("f.yaml", none);
  const YAML::Node list = YAML::Load("k:\n  - 1 mm\n  -\n  - 3 mm\n")["k"];
  const std::vector<Value> items = read_items(doc, {list, {"k", list.Mark()}}, 3, "lengths");
  EXPECT_EQ(support::input_error_of([&] { read_quantity(doc, items[1], Dimension::kLength); }),
            position("f.yaml", list.Mark()) +
                ": k[2]: missing value: expected a length such as "
                "'612.5 mm' (units: m, cm, mm, um, nm, in)");
}

TEST(YamlDocumentTest, PlaceWrittenByAnOverride) {
  const std::vector<Override> sets = {{"a.b", "[1, 2]", "a.b=[1, 2]"}};
  const Document doc("f.yaml", sets);
  EXPECT_EQ(support::input_error_of([&] {
              doc.fail({"a.b", mark_at(0, 0)}, "bad");
            }),
            "--set a.b=[1, 2]: bad");
  EXPECT_EQ(support::input_error_of([&] {
              doc.fail({"a.b[2]", mark_at(0, 0)}, "bad");
            }),
            "--set a.b=[1, 2]: a.b[2]: bad");
  EXPECT_EQ(support::input_error_of([&] {
              doc.fail({"a.c", mark_at(3, 1)}, "bad");
            }),
            "f.yaml:4:2: a.c: bad");
  EXPECT_EQ(doc.overrides_inside("a"), " (with --set a.b=[1, 2])");
  EXPECT_EQ(doc.overrides_inside("a.b"), "");
}

}  // namespace
}  // namespace hexapod::io::yaml_document_test
