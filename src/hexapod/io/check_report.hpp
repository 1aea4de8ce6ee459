// The report of `hexapod check` (analysis/check.hpp): a table of requirement, source, required,
// achieved, margin, PASS/FAIL and what drives it, then a one-line verdict; as text, as JSON (its
// keys: docs/formats.md, "hexapod check --json"; values in the row's display unit), and as
// Markdown for report.md, with figures by file name.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "hexapod/analysis/check.hpp"
#include "hexapod/io/run_provenance.hpp"

namespace hexapod::io {

struct CheckContext {
  std::string design_origin;        // the design file, or "built-in default (...)"
  std::string requirements_origin;  // the requirements file, or "built-in default (...)"
  RunProvenance provenance;  // the inputs read, the overrides, the command, version, revision
};

// One row's numbers in its display unit: "12.34 um", "<= 50.00 um", "+1.310 mm" (a shortfall that
// rounds to zero still shows its sign: "-0.00 um").
std::string check_value_text(double si, const CheckRow& row);
std::string check_required_text(const CheckRow& row);
std::string check_margin_text(const CheckRow& row);

// "PASS: DECam configuration 2 meets all 24 requirements of DECam RFI" or "FAIL: ... fails 2 of
// 24 requirements: range.box, stroke".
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
