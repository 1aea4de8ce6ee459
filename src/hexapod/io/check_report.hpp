// The report of `hexapod check` (analysis/check.hpp): a table of requirement, source, required,
// achieved, margin, PASS/FAIL/NOT EVALUATED and (on its own lines) what drives it or why it is not
// evaluated, then the verdict (pass, fail or incomplete); as text, as JSON (its
// keys: docs/formats.md, "hexapod check --json"; values in the row's display unit), and as
// Markdown for report.md, with figures by file name.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "hexapod/analysis/check.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct CheckContext {
  std::string design_origin;        // the design file, or "built-in default (...)"
  std::string requirements_origin;  // the requirements file, or "built-in default (...)"
  RunProvenance provenance{};  // the inputs read, the overrides, the command, version, revision
  bool reference_points_given = true;  // false: the text says they default to the origin
};

// One row's numbers in a unit that reads well (display_units.hpp: chosen by the row's largest
// magnitude), four significant digits of it, the same decimals for the row's three values:
// "12.34 um", "<= 50.00 um", "+1.310 mm" (a shortfall that rounds to zero still shows its sign:
// "-0.00 um"); "n/a" when not evaluated. The JSON keeps the row's own unit.
std::string check_value_text(std::optional<double> si, const CheckRow& row);
std::string check_required_text(const CheckRow& row);
std::string check_margin_text(const CheckRow& row);

// "PASS: all 27 requirements pass", "FAIL: 2 requirements fail, 6 not evaluated because of them,
// 19 pass" or "INCOMPLETE: 11 not evaluated for missing design data, 9 pass". The text and the
// Markdown follow it with the ids that fail and those not evaluated, by cause.
std::string check_verdict(const CheckResult& result);

std::string check_text(const CheckResult& result, const CheckContext& context);

nlohmann::json check_json(const CheckResult& result, const CheckContext& context);

struct ReportFigure {
  std::string file;  // "range-legs.png", beside report.md
  std::string caption;
};

std::string check_markdown(const CheckResult& result, const CheckContext& context,
                           const std::vector<ReportFigure>& figures);

}  // namespace hexapod::io
