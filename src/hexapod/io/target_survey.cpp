#include "hexapod/io/target_survey.hpp"

#include <optional>
#include <sstream>

#include "hexapod/core/units.hpp"
#include "hexapod/io/file_kinds.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/input_file.hpp"
#include "hexapod/io/input_limits.hpp"
#include "hexapod/io/run_provenance.hpp"
#include "hexapod/io/yaml_document.hpp"

namespace hexapod::io {
namespace {

// The entries K1, K2, ... of one block, each a point.
std::vector<Vec3<double>> read_survey_block(const Document& doc, const Value& value, char kind) {
  const Mapping block(doc, value);
  const std::vector<Mapping::Entry>& entries = block.entries();
  if (entries.empty()) doc.fail(value.place, "expected targets " + std::string(1, kind) + "1, ...");
  if (entries.size() > static_cast<std::size_t>(kMaxTargets))
    doc.fail(value.place, "at most " + std::to_string(kMaxTargets) + " targets");
  std::vector<std::optional<Vec3<double>>> points(entries.size());
  for (const Mapping::Entry& entry : entries) {
    std::size_t index = 0;
    const std::string& key = entry.key;
    bool numbered = key.size() >= 2 && key[0] == kind && key[1] != '0';
    for (std::size_t c = 1; numbered && c < key.size(); ++c)
      numbered = key[c] >= '0' && key[c] <= '9';
    if (numbered && key.size() <= 4) index = std::stoul(key.substr(1));
    if (!numbered || index < 1 || index > entries.size())
      doc.fail({entry.value.place.path, entry.key_mark},
               "expected a target name " + std::string(1, kind) + "1 to " + std::string(1, kind) +
                   std::to_string(entries.size()) + " (numbered without gaps), got " +
                   quote_value(key));
    points[index - 1] = read_point_m(doc, entry.value);
  }
  std::vector<Vec3<double>> out;
  for (const std::optional<Vec3<double>>& p : points) out.push_back(*p);  // keys are unique
  return out;
}

// "4 platform targets (T1 to T4)", "no base targets".
std::string survey_range(char kind, std::size_t count) {
  const std::string what = kind == 'T' ? " platform targets" : " base targets";
  if (count == 0) return "no" + what;
  return std::to_string(count) + what + " (" + std::string(1, kind) + "1 to " +
         std::string(1, kind) + std::to_string(count) + ")";
}

}  // namespace

TargetSurvey read_survey_text(const std::string& text, const std::string& display_name) {
  const YAML::Node root = load_mapping_document(text, display_name, FileKind::kTargetSurvey);
  const Document doc(display_name, kNoOverrides);
  const Mapping top(doc, {root, {"", root.Mark()}});
  top.check_known(kTargetSurveyKeys);
  TargetSurvey survey;
  const std::optional<Value> platform = top.optional("platform_targets");
  const std::optional<Value> base = top.optional("base_targets");
  if (!platform && !base)
    doc.fail({"", root.Mark()}, "expected platform_targets, base_targets or both");
  if (platform) survey.platform = read_survey_block(doc, *platform, 'T');
  if (base) survey.base = read_survey_block(doc, *base, 'B');
  return survey;
}

TargetSurvey read_survey_file(const std::string& path) {
  return read_survey_text(read_input_file(path, TextFormat::kYaml), path);
}

std::string survey_yaml(const TargetSurvey& survey,
                        const std::vector<std::string>& header_comments) {
  std::ostringstream out;
  out << comment_header(header_comments);
  const auto block = [&](const char* key, const std::vector<Vec3<double>>& points, char kind) {
    if (points.empty()) return;
    out << key << ":\n";
    for (std::size_t j = 0; j < points.size(); ++j) {
      out << "  " << kind << j + 1 << ": [";
      for (int a = 0; a < 3; ++a)
        out << (a == 0 ? "" : ", ") << fixed(points[j][a] / units::kMm, 9) << " mm";
      out << "]\n";
    }
  };
  block("platform_targets", survey.platform, 'T');
  block("base_targets", survey.base, 'B');
  return out.str();
}

void check_survey_against(const TargetData& data, const TargetSurvey& survey,
                          const std::string& survey_name) {
  const std::size_t platform = data.platform_targets, base = data.base_targets;
  if (!survey.platform.empty() && survey.platform.size() != platform)
    throw InputError(survey_name + ": platform_targets gives " +
                     survey_range('T', survey.platform.size()) + ", but " + data.source +
                     " sights " + survey_range('T', platform));
  if (survey.base.size() == base) return;
  if (survey_name.empty())
    throw InputError(data.source + ": the data sights " + survey_range('B', base) +
                     ", whose positions in the base frame a survey gives: --targets SURVEY with "
                     "base_targets");
  throw InputError(survey_name + ": base_targets gives " + survey_range('B', survey.base.size()) +
                   ", but " + data.source + " sights " + survey_range('B', base));
}

}  // namespace hexapod::io
