// What the note's figures share (Figures 3-9): the colours of its theta curves (light blue, blue,
// green, red, black for theta = 0, 30, 45, 60, 90 deg), a gamma axis over a full turn, round tic
// steps, and a footnote naming the design.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/plot.hpp"

namespace hexapod::io {

// The design a figure shows, named in its footnote.
struct FigureDesign {
  std::string name;    // "DECam configuration 1"
  std::string origin;  // where it comes from: "configs/decam-configuration-1.yaml"
};

inline constexpr const char* kBlack = "#000000";
inline constexpr const char* kRed = "#e41a1c";
inline constexpr const char* kGreen = "#1b9e3e";
inline constexpr const char* kBlue = "#1f3fd6";
inline constexpr const char* kMagenta = "#d62ad6";
inline constexpr const char* kLightBlue = "#3cb8f0";
// The note's colours for theta = 0, 30, 45, 60, 90 deg (note_series_thetas).
inline constexpr std::array<const char*, 5> kThetaColors = {kLightBlue, kBlue, kGreen, kRed,
                                                            kBlack};
inline constexpr const char* kGammaLabel = "γ (deg)";
// The step of the figures' curves along their x axis, a turn in gamma or delta0: 1 deg, as
// smooth as the note's figures.
inline constexpr double kCurveStep_rad = 1 * units::kDeg;

// "θ = 30°"
std::string theta_label(double theta_rad);

// A panel whose x axis is a full turn in deg, with tics every `tic_step_deg` (the note's 60 deg
// steps by default; wider for narrow panels).
Panel full_turn_panel(std::string title, std::string x_label, std::string y_label,
                      double tic_step_deg = 60);

// Tic positions in [lo, hi] at a round step (1, 2 or 5 times a power of ten), the smallest step
// that gives at most `max_count` of them: labels that do not run into each other. lo < hi.
std::vector<double> round_tics(double lo, double hi, int max_count);

// "Design: NAME (ORIGIN)"
std::string named(const FigureDesign& design);

}  // namespace hexapod::io
