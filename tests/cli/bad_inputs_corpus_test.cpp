// The bad-input corpus (tests/bad_inputs/): every malformed design, requirement set,
// problem file and metrology CSV listed in tests/bad_inputs/cases.tsv, run through the command a
// user would run it with, exits with status 2, prints nothing on standard output, names the file
// and (except for an empty file, which has no lines) the line, contains the case's message
// fragment, shows no crash or uncaught exception, and writes nothing to its --out directory.
// Every file of the corpus is listed, so a new one cannot be left out.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/run_command.hpp"

namespace hexapod::support::bad_inputs_corpus_test {
namespace {

namespace fs = std::filesystem;

const fs::path kCorpus = fs::path(HEXAPOD_SOURCE_DIR) / "tests/bad_inputs";

struct CorpusCase {
  std::string file;      // under tests/bad_inputs/
  std::string fragment;  // the message must contain it
  bool names_line = true;
  friend void PrintTo(const CorpusCase& c, std::ostream* os) { *os << c.file; }
};

std::vector<CorpusCase> corpus_cases() {
  std::vector<CorpusCase> cases;
  std::ifstream in(kCorpus / "cases.tsv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    CorpusCase c;
    std::string names_line;
    std::getline(fields, c.file, '\t');
    std::getline(fields, c.fragment, '\t');
    std::getline(fields, names_line, '\t');
    c.names_line = names_line == "yes";
    cases.push_back(c);
  }
  return cases;
}

// The command line for a corpus file: its directory says which loader it is for.
std::string command_for(const std::string& file, const std::string& out) {
  const std::string path = "tests/bad_inputs/" + file;
  const std::string kind = file.substr(0, file.find('/'));
  if (kind == "design") return "analyze " + path + " --out " + out;
  if (kind == "requirements") return "check --requirements " + path + " --out " + out;
  if (kind == "problem") return "optimize " + path + " --quiet --out " + out;
  if (kind == "metrology")
    return "calibrate configs/decam-configuration-2.yaml " + path + " --out " + out;
  ADD_FAILURE() << file << ": no command for the directory '" << kind << "'";
  return "";
}

TEST(BadInputsCorpus, HasAtLeastFortyCasesAndListsEveryFile) {
  const std::vector<CorpusCase> cases = corpus_cases();
  EXPECT_GE(cases.size(), 40u);
  std::set<std::string> listed;
  for (const CorpusCase& c : cases) {
    EXPECT_TRUE(listed.insert(c.file).second) << c.file << " is listed twice";
    EXPECT_TRUE(fs::exists(kCorpus / c.file)) << c.file << " is listed but missing";
    EXPECT_FALSE(c.fragment.empty()) << c.file;
  }
  for (const auto& entry : fs::recursive_directory_iterator(kCorpus)) {
    if (!entry.is_regular_file() || entry.path().filename() == "cases.tsv") continue;
    const std::string relative = fs::relative(entry.path(), kCorpus).generic_string();
    EXPECT_TRUE(listed.count(relative)) << relative << " is in the corpus but not in cases.tsv";
  }
}

class BadInputsCorpusCase : public ::testing::TestWithParam<CorpusCase> {};

TEST_P(BadInputsCorpusCase, ExitsTwoNamingTheFileAndLineWritingNothing) {
  const CorpusCase& c = GetParam();
  const fs::path out =
      fs::temp_directory_path() / ("hexapod-corpus-" + std::to_string(::getpid()) + "-" +
                                   std::to_string(std::hash<std::string>()(c.file)));
  fs::remove_all(out);
  const CommandResult r = run_hexapod(command_for(c.file, out.string()));
  const std::string path = "tests/bad_inputs/" + c.file;
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("hexapod: error: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(c.fragment), std::string::npos)
      << "expected '" << c.fragment << "' in " << r.err;
  if (c.names_line) {
    EXPECT_TRUE(std::regex_search(
        r.err, std::regex(std::regex_replace(path, std::regex(R"([.])"), R"(\.)") + ":[0-9]+")))
        << r.err;
  }
  for (const char* crash : {"terminate called", "what():", "Aborted", "Segmentation", "-nan"})
    EXPECT_EQ(r.err.find(crash), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out)) << out;
  fs::remove_all(out);
}

INSTANTIATE_TEST_SUITE_P(Corpus, BadInputsCorpusCase, ::testing::ValuesIn(corpus_cases()),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) {
                           std::string name = info.param.file;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace hexapod::support::bad_inputs_corpus_test
