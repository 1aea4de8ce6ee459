#include "hexapod/design/term_labels.hpp"

#include <vector>

#include "hexapod/analysis/analysis.hpp"
#include "hexapod/core/deflection_worst.hpp"

namespace hexapod {
namespace {

std::string leg(int i) { return "leg " + std::to_string(i + 1); }

std::vector<int> toleranced_axes(const TermSetup& s) {
  std::vector<int> axes;
  for (int a = 0; a < 6; ++a)
    if (s.half_width[a]) axes.push_back(a);
  return axes;
}

// "x, positive": piece q of two per axis that `axes` selects.
template <typename Selected>
std::string signed_axis_label(Selected selected, int q) {
  int axis = 0;
  for (int seen = -1; axis < 6; ++axis)
    if (selected(axis) && ++seen == q / 2) break;
  return std::string(kAxisNames[axis]) + (q % 2 == 0 ? ", positive" : ", negative");
}

std::string limited_axis_label(const AxisValues& limit, int q) {
  return signed_axis_label([&](int k) { return limit[k].has_value(); }, q);
}

}  // namespace

std::string pose_label(int pose) {
  return pose == 0 ? std::string("nominal pose") : "corner " + std::to_string(pose);
}

std::string leg_label(const TermSetup&, int q) { return leg(q); }

std::string mode_label(const TermSetup&, int q) { return "mode " + std::to_string(q + 1); }

std::string nominal_label(const TermSetup&, int) { return "nominal pose"; }

std::string pose_only_label(const TermSetup&, int q) { return pose_label(q); }

std::string axis_pose_label(const TermSetup& s, int q) {
  const std::vector<int> axes = toleranced_axes(s);
  const int n = static_cast<int>(axes.size());
  return std::string(kAxisNames[axes[q % n]]) + ", " + pose_label(q / n);
}

std::string every_axis_pose_label(const TermSetup&, int q) {
  return std::string(kAxisNames[q % 6]) + ", " + pose_label(q / 6);
}

std::string mode_gap_label(const TermSetup&, int q) {
  return "modes " + std::to_string(q + 1) + "-" + std::to_string(q + 2);
}

int toleranced_axis_part(const TermSetup& s, int q) {
  const std::vector<int> axes = toleranced_axes(s);
  return axes[q % static_cast<int>(axes.size())];
}

int every_axis_part(const TermSetup&, int q) { return q % 6; }

int mode_part(const TermSetup&, int q) { return q; }

std::string leg_pose_label(const TermSetup&, int q) {
  return leg(q % 6) + ", " + pose_label(q / 6);
}

std::string joint_pose_label(const TermSetup&, int q) {
  return leg((q % 12) / 2) + (q % 2 == 0 ? " base joint, " : " platform joint, ") +
         pose_label(q / 12);
}

std::string leg_pair_pose_label(const TermSetup&, int q) {
  int pair = q % 15, i = 0;
  while (pair >= kLegs - 1 - i) pair -= kLegs - 1 - i++;
  return "legs " + std::to_string(i + 1) + "-" + std::to_string(i + 2 + pair) + ", " +
         pose_label(q / 15);
}

std::string stroke_use_label(const TermSetup&, int q) {
  return leg((q % 12) / 2) + (q % 2 == 0 ? " extending, " : " retracting, ") +
         pose_label(q / 12 + 1);
}

std::string measure_label(const TermSetup& s, int q) {
  if (s.measure.axes == DeflectionAxes::kWeighted)
    return signed_axis_label([&](int k) { return s.measure.weights[k] != 0; }, q);
  const std::string pair = s.measure.axes == DeflectionAxes::kTilt ? "tilt" : "lateral";
  if (q == kPairSamples) return pair + ", worst direction";
  return pair + ", " + std::to_string(q * 360 / kPairSamples) + " deg";
}

std::string deflection_label(const TermSetup& s, int q) {
  return limited_axis_label(s.deflection_limit, q);
}

std::string focus_move_label(const TermSetup& s, int q) {
  return limited_axis_label(s.focus_limit, q);
}

}  // namespace hexapod
