#include "hexapod/io/check_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "hexapod/core/units.hpp"
#include "hexapod/io/check_row_text.hpp"
#include "hexapod/io/format.hpp"

namespace hexapod::io {
namespace {

// Decimals for a value shown in `unit`.
int decimals(const std::string& unit) {
  if (unit == "um" || unit == "Hz") return 2;
  if (unit == "mm" || unit == "arcsec" || unit == "deg" || unit.empty()) return 3;
  return 0;  // N
}

}  // namespace

std::string check_value_text(double si, const CheckRow& row) {
  const std::string number = fixed(si / row.unit_si, decimals(row.unit));
  return row.unit.empty() ? number : number + " " + row.unit;
}

std::string check_required_text(const CheckRow& row) {
  return std::string(row.sense == Sense::kAtMost ? "<= " : ">= ") +
         check_value_text(row.required, row);
}

// "+1.310 mm", "-0.583"; a shortfall that rounds to zero still shows its sign ("-0.00 um").
std::string check_margin_text(const CheckRow& row) {
  const std::string text = check_value_text(row.margin, row);
  if (row.margin >= 0) return "+" + text;
  return text.front() == '-' ? text : "-" + text;
}

namespace {

std::string source_text(const CheckRow& row) { return source_kind_name(row.provenance.kind); }

// A Markdown table cell: '|' escaped, as in "|F/w|".
std::string cell(const std::string& text) {
  std::string out;
  for (const char c : text) {
    if (c == '|') out += '\\';
    out += c;
  }
  return out;
}

std::vector<const CheckRow*> failures(const CheckResult& r) {
  std::vector<const CheckRow*> failed;
  for (const CheckRow& row : r.rows)
    if (!row.pass) failed.push_back(&row);
  return failed;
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

}  // namespace

std::string check_verdict(const CheckResult& r) {
  const std::vector<const CheckRow*> failed = failures(r);
  const std::string count = std::to_string(r.rows.size());
  if (failed.empty())
    return "PASS: " + r.design_name + " meets all " + count + " requirements of " +
           r.requirements_name;
  std::string ids;
  for (const CheckRow* row : failed) ids += (ids.empty() ? "" : ", ") + row->id;
  return "FAIL: " + r.design_name + " fails " + std::to_string(failed.size()) + " of " + count +
         " requirements of " + r.requirements_name + ": " + ids;
}

std::string check_text(const CheckResult& r, const CheckContext& context) {
  std::ostringstream out;
  out << "hexapod check: " << r.design_name << " against " << r.requirements_name << "\n"
      << provenance_text(context.provenance, "") << "plane: " << reference_point_words(r.plane)
      << " (tolerances, range of motion and deflection are about it)\n\n";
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
      << "  " << pad_left("margin", w(margin_width)) << "  result  driven by\n";
  for (const CheckRow& row : r.rows) {
    out << pad_right(row.id, w(id_width)) << "  " << pad_right(source_text(row), 10) << "  "
        << pad_left(check_required_text(row), w(required_width)) << "  "
        << pad_left(check_value_text(row.achieved, row), w(achieved_width)) << "  "
        << pad_left(check_margin_text(row), w(margin_width)) << "  " << (row.pass ? "PASS" : "FAIL")
        << "    " << check_driver_text(row) << "\n";
  }
  out << "\n";
  if (r.range) out << range_summary(r) << "\n";
  out << "Ranges: the largest scale s for which s times the required range fits (>= 1 meets "
         "it).\n"
      << "Margins are in the requirement's unit; positive is met.\n\n"
      << check_verdict(r) << "\n";
  return out.str();
}

nlohmann::json check_json(const CheckResult& r, const CheckContext& context) {
  nlohmann::json rows = nlohmann::json::array();
  for (const CheckRow& row : r.rows) {
    rows.push_back({{"id", row.id},
                    {"requirement", check_requirement_text(row)},
                    {"source", source_text(row)},
                    {"basis", row.provenance.basis},
                    {"sense", row.sense == Sense::kAtMost ? "at_most" : "at_least"},
                    {"required", row.required / row.unit_si},
                    {"achieved", row.achieved / row.unit_si},
                    {"unit", row.unit},
                    {"margin", row.margin / row.unit_si},
                    {"pass", row.pass},
                    {"driver", check_driver_text(row)}});
  }
  nlohmann::json j = {
      {"verdict", r.pass ? "pass" : "fail"},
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
      << "**" << check_verdict(r) << "**\n\n"
      << "- Design: `" << context.design_origin << "`\n"
      << "- Requirements: `" << context.requirements_origin << "`\n"
      << "- Plane: the " << reference_point_words(r.plane)
      << " (tolerances, range of motion and deflection are about it)\n";
  if (r.range) out << "- " << range_summary(r) << "\n";
  out << "\n"
      << provenance_markdown(context.provenance) << "## Requirements\n\n"
      << "| requirement | source | required | achieved | margin | result | driven by |\n"
      << "|---|---|---:|---:|---:|---|---|\n";
  for (const CheckRow& row : r.rows) {
    out << "| `" << row.id << "` " << cell(check_requirement_text(row)) << " | " << source_text(row)
        << " | " << check_required_text(row) << " | " << check_value_text(row.achieved, row)
        << " | " << check_margin_text(row) << " | " << (row.pass ? "PASS" : "FAIL") << " | "
        << cell(check_driver_text(row)) << " |\n";
  }
  out << "\nRanges: the largest scale s for which s times the required range fits (>= 1 meets "
         "it). Margins are in the requirement's unit; positive is met.\n\n"
      << "## Where each requirement comes from\n\n"
      << "| requirement | source | basis |\n|---|---|---|\n";
  for (const CheckRow& row : r.rows)
    out << "| `" << row.id << "` | " << source_text(row) << " | " << cell(row.provenance.basis)
        << " |\n";
  if (!figures.empty()) {
    out << "\n## Figures\n\n";
    for (const ReportFigure& f : figures) out << "![" << f.caption << "](" << f.file << ")\n\n";
  }
  return out.str();
}

}  // namespace hexapod::io
