#include "hexapod/io/check_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "hexapod/core/units.hpp"
#include "hexapod/io/check_row_text.hpp"
#include "hexapod/io/design_loader.hpp"
#include "hexapod/io/display_units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/markdown_table.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

constexpr int kSignificant = 4;
constexpr int kSmallestSignificant = 2;

bool is_length(const std::string& unit) { return unit == "um" || unit == "mm" || unit == "m"; }
bool is_angle(const std::string& unit) { return unit == "arcsec" || unit == "deg"; }

// The unit a row reads well in: lengths and angles by the row's largest magnitude
// (display_units.hpp), the rest in the row's own unit.
DisplayUnit shown_unit(const CheckRow& row) {
  const double largest = std::max(std::abs(row.required), std::abs(row.achieved.value_or(0)));
  if (is_length(row.unit)) return length_unit_for(largest);
  if (is_angle(row.unit)) return angle_unit_for(largest);
  return {row.unit.c_str(), row.unit_si};
}

// Decimals for `significant` digits of a magnitude (in the shown unit).
int decimals_for(double magnitude, int significant) {
  if (!(magnitude > 0)) return 0;
  return significant - 1 - static_cast<int>(std::floor(std::log10(magnitude)));
}

// The same decimals for the row's three values: kSignificant digits of the larger of required and
// achieved, and at least kSmallestSignificant of the smaller (0.061 mm beside 10 mm).
int row_decimals(const CheckRow& row, DisplayUnit unit) {
  const double a = std::abs(row.required) / unit.si_per_unit;
  const double b = std::abs(row.achieved.value_or(0)) / unit.si_per_unit;
  const double larger = std::max(a, b), smaller = std::min(a, b) > 0 ? std::min(a, b) : larger;
  if (!(larger > 0)) return kSignificant - 1;
  return std::clamp(
      std::max(decimals_for(larger, kSignificant), decimals_for(smaller, kSmallestSignificant)), 0,
      6);
}

}  // namespace

std::string check_value_text(std::optional<double> si, const CheckRow& row) {
  if (!si) return "n/a";
  const DisplayUnit unit = shown_unit(row);
  const std::string number = fixed(*si / unit.si_per_unit, row_decimals(row, unit));
  return std::string(unit.name).empty() ? number : number + " " + unit.name;
}

std::string check_required_text(const CheckRow& row) {
  return std::string(row.sense == Sense::kAtMost ? "<= " : ">= ") +
         check_value_text(row.required, row);
}

// "+1.310 mm", "-0.583"; a shortfall that rounds to zero still shows its sign ("-0.00 um").
std::string check_margin_text(const CheckRow& row) {
  if (!row.margin) return "n/a";
  const std::string text = check_value_text(row.margin, row);
  if (*row.margin >= 0) return "+" + text;
  return text.front() == '-' ? text : "-" + text;
}

namespace {

std::string source_text(const CheckRow& row) { return source_kind_name(row.provenance.kind); }

std::vector<const CheckRow*> rows_with(const CheckResult& r, CheckStatus status) {
  std::vector<const CheckRow*> rows;
  for (const CheckRow& row : r.rows)
    if (row.status == status) rows.push_back(&row);
  return rows;
}

std::string id_list(const std::vector<const CheckRow*>& rows) {
  std::string ids;
  for (const CheckRow* row : rows) ids += (ids.empty() ? "" : ", ") + row->id;
  return ids;
}

std::string count_text(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string range_summary(const CheckResult& r) {
  if (!r.range) return "";
  const RangeOfMotionAnalysis& a = *r.range;
  return "Range of motion about the " + std::string(reference_point_words(r.plane)) + ": " +
         std::to_string(a.corners) + " corners, " + std::to_string(a.axis_ends) +
         " axis ends and " + std::to_string(a.samples) +
         " Sobol points inside the box; the largest scales are searched along the ray through "
         "each (steps of 1/16, then bisection to 1e-4)." +
         (a.all_reachable ? "" : " SINGULAR poses lie inside the box.");
}

const char* verdict_word(CheckVerdict v) {
  switch (v) {
    case CheckVerdict::kPass:
      return "PASS";
    case CheckVerdict::kFail:
      return "FAIL";
    case CheckVerdict::kIncomplete:
      return "INCOMPLETE";
  }
  return "";
}

// The rows not evaluated, by cause in words, in the order the causes first appear.
std::vector<std::pair<std::string, std::vector<const CheckRow*>>> by_cause(const CheckResult& r) {
  std::vector<std::pair<std::string, std::vector<const CheckRow*>>> causes;
  for (const CheckRow* row : rows_with(r, CheckStatus::kNotEvaluated)) {
    const std::string because = not_evaluated_text(*row);
    auto it = std::find_if(causes.begin(), causes.end(),
                           [&](const auto& c) { return c.first == because; });
    if (it == causes.end()) it = causes.insert(causes.end(), {because, {}});
    it->second.push_back(row);
  }
  return causes;
}

// The rows a cause names that fail themselves (FailsAtNominalPose).
bool caused_by_failure(const CheckRow& row) {
  return row.not_evaluated_because &&
         std::holds_alternative<FailsAtNominalPose>(*row.not_evaluated_because);
}

// Each line of the verdict after the first: what fails, what is not evaluated and why.
std::vector<std::string> verdict_details(const CheckResult& r) {
  std::vector<std::string> lines;
  const std::vector<const CheckRow*> failed = rows_with(r, CheckStatus::kFail);
  if (!failed.empty()) lines.push_back("fail: " + id_list(failed));
  for (const auto& [because, rows] : by_cause(r))
    lines.push_back("not evaluated because " + because + ": " + id_list(rows));
  return lines;
}

}  // namespace

std::string check_verdict(const CheckResult& r) {
  const std::size_t failed = rows_with(r, CheckStatus::kFail).size();
  const std::vector<const CheckRow*> skipped = rows_with(r, CheckStatus::kNotEvaluated);
  const std::size_t passed = rows_with(r, CheckStatus::kPass).size();
  const std::size_t after_failure = std::count_if(
      skipped.begin(), skipped.end(), [](const CheckRow* row) { return caused_by_failure(*row); });
  const std::size_t for_data = skipped.size() - after_failure;
  std::string text = std::string(verdict_word(r.verdict)) + ": ";
  if (r.verdict == CheckVerdict::kPass)
    return text + "all " + std::to_string(r.rows.size()) + " requirements pass";
  std::vector<std::string> parts;
  if (failed) parts.push_back(count_text(failed, "requirement fails", "requirements fail"));
  if (after_failure)
    parts.push_back(std::to_string(after_failure) + " not evaluated because of " +
                    (failed == 1 ? "it" : "them"));
  if (for_data)
    parts.push_back(std::to_string(for_data) + " not evaluated for missing design data");
  parts.push_back(std::to_string(passed) + " pass");
  for (std::size_t k = 0; k < parts.size(); ++k) text += (k ? ", " : "") + parts[k];
  return text;
}

std::string check_text(const CheckResult& r, const CheckContext& context) {
  std::ostringstream out;
  out << wrapped("hexapod check: " + r.design_name + " against " + r.requirements_name, "")
      << provenance_text(context.provenance, "") << "plane: " << reference_point_words(r.plane)
      << " (tolerances, range of motion and deflection are about it)\n"
      << (context.reference_points_given ? "" : wrapped(kDefaultReferencePointsNote, "")) << "\n";
  std::size_t id_width = 11, required_width = 8, achieved_width = 8, margin_width = 6;
  for (const CheckRow& row : r.rows) {
    id_width = std::max(id_width, row.id.size());
    required_width = std::max(required_width, check_required_text(row).size());
    achieved_width = std::max(achieved_width, check_value_text(row.achieved, row).size());
    margin_width = std::max(margin_width, check_margin_text(row).size());
  }
  const auto w = [](std::size_t n) { return static_cast<int>(n); };
  out << pad_right("requirement", w(id_width)) << "  " << pad_right("source", 10) << "  "
      << pad_left("required", w(required_width)) << "  " << pad_left("achieved", w(achieved_width))
      << "  " << pad_left("margin", w(margin_width)) << "  result\n";
  // What drives each row (or why it is not evaluated) on its own indented lines.
  for (const CheckRow& row : r.rows) {
    out << pad_right(row.id, w(id_width)) << "  " << pad_right(source_text(row), 10) << "  "
        << pad_left(check_required_text(row), w(required_width)) << "  "
        << pad_left(check_value_text(row.achieved, row), w(achieved_width)) << "  "
        << pad_left(check_margin_text(row), w(margin_width)) << "  "
        << check_status_text(row.status) << "\n"
        << wrapped(check_driver_text(row), "    ");
  }
  out << "\n";
  if (r.range) out << wrapped(range_summary(r), "");
  out << "Ranges: the largest scale s for which s times the required range fits (>= 1 meets "
         "it).\n"
      << "Margins are in the requirement's unit; positive is met.\n\n"
      << wrapped(check_verdict(r), "");
  for (const std::string& line : verdict_details(r)) out << wrapped(line, "  ");
  return out.str();
}

namespace {

const char* status_key(CheckStatus s) {
  switch (s) {
    case CheckStatus::kPass:
      return "pass";
    case CheckStatus::kFail:
      return "fail";
    case CheckStatus::kNotEvaluated:
      return "not_evaluated";
  }
  return "";
}

const char* verdict_key(CheckVerdict v) {
  switch (v) {
    case CheckVerdict::kPass:
      return "pass";
    case CheckVerdict::kFail:
      return "fail";
    case CheckVerdict::kIncomplete:
      return "incomplete";
  }
  return "";
}

nlohmann::json in_unit(std::optional<double> si, const CheckRow& row) {
  return si ? nlohmann::json(*si / row.unit_si) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json check_json(const CheckResult& r, const CheckContext& context) {
  nlohmann::json rows = nlohmann::json::array();
  for (const CheckRow& row : r.rows) {
    const bool evaluated = row.status != CheckStatus::kNotEvaluated;
    rows.push_back(
        {{"id", row.id},
         {"requirement", check_requirement_text(row)},
         {"source", source_text(row)},
         {"basis", row.provenance.basis},
         {"sense", row.sense == Sense::kAtMost ? "at_most" : "at_least"},
         {"required", row.required / row.unit_si},
         {"achieved", in_unit(row.achieved, row)},
         {"unit", row.unit},
         {"margin", in_unit(row.margin, row)},
         {"status", status_key(row.status)},
         {"not_evaluated_because",
          evaluated ? nlohmann::json(nullptr) : nlohmann::json(not_evaluated_text(row))},
         {"driver", evaluated ? nlohmann::json(check_driver_text(row)) : nlohmann::json(nullptr)}});
  }
  nlohmann::json j = {
      {"verdict", verdict_key(r.verdict)},
      {"summary", check_verdict(r)},
      {"design", {{"name", r.design_name}, {"file", context.design_origin}}},
      {"requirement_set", {{"name", r.requirements_name}, {"file", context.requirements_origin}}},
      {"plane", std::string(reference_point_name(r.plane))},
      {"requirements", rows},
      {"provenance", provenance_json(context.provenance)}};
  if (r.range) {
    const RangeOfMotionAnalysis& a = *r.range;
    // A capped scale means "at least this": nothing bound up to the search's cap.
    nlohmann::json scales = nlohmann::json::object(), capped = nlohmann::json::object();
    for (int k = 0; k < 6; ++k) {
      if (!a.axis_scale[k]) continue;
      scales[kAxisNames[k]] = a.axis_scale[k]->scale;
      capped[kAxisNames[k]] = a.axis_scale[k]->capped;
    }
    scales["box"] = a.box_scale.scale;
    capped["box"] = a.box_scale.capped;
    j["range_of_motion"] = {{"corners", a.corners},    {"axis_ends", a.axis_ends},
                            {"samples", a.samples},    {"all_reachable", a.all_reachable},
                            {"largest_scale", scales}, {"largest_scale_capped", capped}};
  }
  return j;
}

std::string check_markdown(const CheckResult& r, const CheckContext& context,
                           const std::vector<ReportFigure>& figures) {
  std::ostringstream out;
  out << "# " << r.design_name << " against " << r.requirements_name << "\n\n"
      << "**" << check_verdict(r) << "**\n\n";
  for (const std::string& line : verdict_details(r)) out << "- " << line << "\n";
  if (r.verdict != CheckVerdict::kPass) out << "\n";
  out << "- Design: `" << context.design_origin << "`\n"
      << "- Requirements: `" << context.requirements_origin << "`\n"
      << "- Plane: the " << reference_point_words(r.plane)
      << " (tolerances, range of motion and deflection are about it)\n";
  if (r.range) out << "- " << range_summary(r) << "\n";
  out << "\n"
      << provenance_markdown(context.provenance) << "## Requirements\n\n"
      << "| requirement | source | required | achieved | margin | result | driven by |\n"
      << "|---|---|---:|---:|---:|---|---|\n";
  for (const CheckRow& row : r.rows) {
    out << "| `" << row.id << "` " << markdown_cell(check_requirement_text(row)) << " | "
        << source_text(row) << " | " << check_required_text(row) << " | "
        << check_value_text(row.achieved, row) << " | " << check_margin_text(row) << " | "
        << check_status_text(row.status) << " | " << markdown_cell(check_driver_text(row))
        << " |\n";
  }
  out << "\nRanges: the largest scale s for which s times the required range fits (>= 1 meets "
         "it). Margins are in the requirement's unit; positive is met.\n\n"
      << "## Where each requirement comes from\n\n"
      << "| requirement | source | basis |\n|---|---|---|\n";
  for (const CheckRow& row : r.rows)
    out << "| `" << row.id << "` | " << source_text(row) << " | "
        << markdown_cell(row.provenance.basis) << " |\n";
  if (!figures.empty()) {
    out << "\n## Figures\n\n";
    for (const ReportFigure& f : figures) out << "![" << f.caption << "](" << f.file << ")\n\n";
  }
  return out.str();
}

}  // namespace hexapod::io
