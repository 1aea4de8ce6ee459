// Loading a requirement set (analysis/requirements.hpp) from YAML, every message naming the place
// ("FILE:LINE:COLUMN: key.path: message", io/yaml_document.hpp). All errors are InputError.
//
//   name: DECam RFI                       required
//   source: ...                           optional, the document as a whole
//   plane: focal_plane                    motion_plate | centre_of_mass | focal_plane (default)
//   Every block below is optional and has `source: rfi | spec | note | assumption` (required) and
//   `basis: "..."` (a line of where or why). Axis keys: x, y, z, theta_x, theta_y, theta_z.
//   orientations:    zenith_angle: [0 deg, 90 deg]   rotation: [0 deg, 360 deg]
//   tolerances:      x: 25 um ...                    +- half widths at the plane
//   actuator:        step: 3 um   load_rating: 25 kN
//   range_of_motion: x: 5 mm (that is +-5 mm) or x: [-2 mm, 8 mm] ...   about the plane's point
//   stroke:          change: [-25 mm, 25 mm] (about each leg's nominal length) or
//                    length: [650 mm, 720 mm]; either may be a list of six pairs
//   joint_cone:      half_angle: 8 deg   axes: nominal_leg (default) | plate_normal
//   clearance:       leg_diameter: 90 mm (or six)   min_gap: 10 mm
//   conditioning:    max_condition: 20   length_scale: 900 mm (optional)
//   deflection:      max: {x: 25 um, ...}   corrected: false (default) | true
//                    aligned_at: [0 deg, 0 deg] (theta, gamma; default the zenith)
//   focus_move:      distance: 10 mm   max: {x: 25 um, ...} (default: the tolerances)
//   first_mode:      min_frequency: 20 Hz
#pragma once

#include <string>

#include "hexapod/analysis/requirements.hpp"

namespace hexapod::io {

Requirements load_requirements_file(const std::string& path);

// The same for YAML text; `display_name` stands for the file in messages.
Requirements load_requirements_text(const std::string& yaml_text, const std::string& display_name);

}  // namespace hexapod::io
