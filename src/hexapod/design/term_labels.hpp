// What a piece is about, by the layout of its group's pieces (term_families.hpp): the text inside
// the brackets of "allowed_step[theta_x, corner 3]" or "clearance[legs 1-2, nominal pose]", and
// the part (axis or mode) it belongs to. q is the piece's index in its group; pose 0 is the
// nominal pose, pose k the k-th corner.
#pragma once

#include <string>

#include "hexapod/design/term_setup.hpp"

namespace hexapod {

std::string pose_label(int pose);  // "nominal pose", "corner 3"

// clang-format off
std::string leg_label(const TermSetup& s, int q);            // 6:              "leg 2"
std::string mode_label(const TermSetup& s, int q);           // 6:              "mode 2"
std::string nominal_label(const TermSetup& s, int q);        // 1:              "nominal pose"
std::string pose_only_label(const TermSetup& s, int q);      // 1 per pose:     "corner 3"
std::string axis_pose_label(const TermSetup& s, int q);      // axes per pose:  "theta_x, corner 3"
std::string every_axis_pose_label(const TermSetup& s, int q);  // 6 per pose:   "theta_x, corner 3"
std::string mode_gap_label(const TermSetup& s, int q);       // 5:              "modes 1-2"
std::string leg_pose_label(const TermSetup& s, int q);       // 6 per pose:     "leg 2, corner 3"
std::string joint_pose_label(const TermSetup& s, int q);     // 12 per pose:    "leg 2 base joint, corner 3"
std::string leg_pair_pose_label(const TermSetup& s, int q);  // 15 per pose:    "legs 1-2, corner 3"
std::string stroke_use_label(const TermSetup& s, int q);     // 12 per corner:  "leg 2 extending, corner 3"
std::string measure_label(const TermSetup& s, int q);        // the measure:    "x, positive", "lateral, 40 deg", "lateral, worst"
std::string deflection_label(const TermSetup& s, int q);     // 2 per limited axis: "theta_x, negative"
std::string focus_move_label(const TermSetup& s, int q);     // 2 per limited axis: "z, positive"
// clang-format on

// The parts: the axis of a toleranced-axes-per-pose layout, of a six-axes-per-pose layout, the
// mode of a six-modes layout.
int toleranced_axis_part(const TermSetup& s, int q);
int every_axis_part(const TermSetup& s, int q);
int mode_part(const TermSetup& s, int q);
}  // namespace hexapod
