#include "hexapod/io/truth_report.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/display_columns.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

constexpr int kTruthColumnWidth = 10;  // as calibrate's parameter tables

// "1.23", "-0.05"; "n/a" for none.
std::string sigmas_text(const std::optional<double>& normalized) {
  return normalized ? fixed(*normalized, 2) : "n/a";
}

}  // namespace

std::string truth_text(const Calibration& fit, const TruthComparison& truth,
                       const std::string& file) {
  std::vector<int> parameters;
  for (int p = 0; p < kLegParameters; ++p) {
    bool free = false;
    for (const LegCalibration& leg : fit.legs) free = free || leg.free[p];
    if (free) parameters.push_back(p);
  }
  // [leg][parameter] -> the error's index in truth.errors.
  std::array<std::array<int, kLegParameters>, kLegs> at{};
  for (auto& leg : at) leg.fill(-1);
  for (std::size_t k = 0; k < truth.errors.size(); ++k)
    at[truth.errors[k].leg][truth.errors[k].parameter] = static_cast<int>(k);
  std::vector<DisplayColumn> unit;
  for (const int p : parameters) {
    std::vector<double> values;
    for (const TruthError& e : truth.errors)
      if (e.parameter == p) values.push_back(e.error);
    unit.push_back(p == kGain ? ratio_column(values) : length_column(values));
  }
  std::ostringstream out;
  const auto table = [&](bool in_sigmas) {
    out << "leg ";
    for (const int p : parameters) out << pad_left(leg_parameter_name(p), kTruthColumnWidth);
    out << "\n    ";
    for (const DisplayColumn& u : unit)
      out << pad_left(in_sigmas ? "sigma" : u.unit.name, kTruthColumnWidth);
    out << "\n";
    for (int i = 0; i < kLegs; ++i) {
      out << "  " << i + 1 << " ";
      for (std::size_t c = 0; c < parameters.size(); ++c) {
        const int k = at[i][parameters[c]];
        std::string cell = "held";
        if (k >= 0)
          cell = in_sigmas ? sigmas_text(truth.errors[k].normalized)
                           : unit[c].text(truth.errors[k].error);
        out << pad_left(cell, kTruthColumnWidth);
      }
      out << "\n";
    }
  };
  out << wrap_text("against the truth " + file + ": fitted minus truth", "", "  ");
  table(false);
  out << "\nthe same in units of the reported 1 sigma:\n";
  table(true);
  std::string summary =
      "normalized errors over " + std::to_string(truth.normalized_count) + " parameters: ";
  if (truth.normalized_rms && truth.largest) {
    summary += "rms " + fixed(*truth.normalized_rms, 2) + ", largest " +
               fixed(*truth.largest->normalized, 2) + " (leg " +
               std::to_string(truth.largest->leg + 1) + ", " +
               leg_parameter_name(truth.largest->parameter) + "), " + std::to_string(truth.beyond) +
               " beyond " + fixed(kTruthSigmas, 0) + " sigma";
  } else {
    summary += "n/a (no parameter has a positive, finite sigma)";
  }
  out << wrap_text(summary, "", "  ");
  return out.str();
}

nlohmann::json truth_json(const TruthComparison& truth, const std::string& file) {
  const auto optional = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  };
  nlohmann::json parameters = nlohmann::json::array();
  for (const TruthError& e : truth.errors) {
    const bool gain = e.parameter == kGain;
    parameters.push_back({{"leg", e.leg + 1},
                          {"parameter", leg_parameter_name(e.parameter)},
                          {"error", gain ? e.error : e.error / units::kMm},
                          {"unit", gain ? "relative" : "mm"},
                          {"normalized", optional(e.normalized)}});
  }
  nlohmann::json largest = nullptr;
  if (truth.largest)
    largest = {{"leg", truth.largest->leg + 1},
               {"parameter", leg_parameter_name(truth.largest->parameter)},
               {"normalized", *truth.largest->normalized}};
  return {{"file", file},
          {"parameters", parameters},
          {"count", truth.normalized_count},
          {"normalized_rms", optional(truth.normalized_rms)},
          {"largest", largest},
          {"beyond_3_sigma", truth.beyond}};
}

}  // namespace hexapod::io
