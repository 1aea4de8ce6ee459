// Loading a design config from YAML into a Design, with validation whose every
// message names the place: "FILE:LINE:COLUMN: key.path: message" (1-based, key paths dotted with
// 1-based [i] for sequence entries, e.g. geometry.motion_ring_angles[3]), or "--set TEXT: message"
// for a value that came from an override. All errors are InputError.
//
//   name: DECam configuration 2          required, not empty
//   source: Gutierrez & Stefanik (2008)  optional
//   geometry:
//     type: rings                        ring parameters (note Eqs. 1-2, Tables 1-2)
//     motion_ring_radius: 612.5 mm       r > 0          fixed_ring_radius: 715.0 mm    R > 0
//     plate_separation: 697 mm           A > 0          joint_plane_separation: 500 mm A' > 0
//     motion_ring_angles: [6 angles]     alpha_i        fixed_ring_angles: [6 angles]  beta_i
//     ring_rotation: 0 deg               delta0, optional (default 0)
//     cm_above_motion_plate: 100 mm      B              focal_plane_above_cm: 578 mm   C
//   or
//   geometry:
//     type: joints                       explicit joints
//     base_joints: [6 x [x, y, z]]       a_i, base frame
//     platform_joints: [6 x [x, y, z]]   b_i, platform frame
//     platform_pose:                     optional, default identity: the nominal base_T_platform
//       translation: [x, y, z]           required in platform_pose
//       rotation: [tx, ty, tz]           optional (default 0): R = Rx(tx) Ry(ty) Rz(tz) (Eq. 33)
//     reference_points: {motion_plate: [x, y, z], centre_of_mass: [...], focal_plane: [...]}
//   payload:                             optional (note Section 5, Appendix C)
//     mass: 3000 kg
//     inertia: {xx:, yy:, zz:, xy:, xz:, yz:}   about the centre of mass, platform axes; or
//     cylinder: {diameter: 1.2 m, length: 1.5 m} a solid-cylinder estimate about the platform z
//     axis
//   legs:                                optional; each value for all legs or a list of six
//     modulus: 200 GPa                   E, with diameter: 1 in (a solid bar) or area: 5.07 cm^2;
//     axial_stiffness: 150 N/um          or the whole leg body's stiffness instead
//     joint_stiffness: 500 N/um          optional, in series (both joints together)
//     actuator_stiffness: 300 N/um       optional, in series
//   readings:                            optional: how the actuators report length, L_i =
//     offset: 0.5 mm                     offset_i + gain_i * reading_i (a length, any sign; one
//     gain: 1.0002                       or six each; gain a positive number; defaults 0 and 1)
//
// Quantities carry units (io/quantity.hpp); unknown and duplicate keys are errors. The geometry
// must pass check_geometry (no coincident joints, nonsingular Jacobian).
#pragma once

#include <string>
#include <vector>

#include "hexapod/core/design.hpp"
#include "hexapod/io/yaml_document.hpp"

namespace hexapod::io {

// Splits "path=value" at the first '='. Throws InputError if there is no '=' or the path is empty.
Override parse_override(const std::string& text);

// Reads the design in the file at `path` (named as given in messages), applying `overrides` in
// order to the YAML tree before validation. Throws InputError.
Design load_design_file(const std::string& path, const std::vector<Override>& overrides = {});

// The same for YAML text; `display_name` stands for the file in messages.
Design load_design_text(const std::string& yaml_text, const std::string& display_name,
                        const std::vector<Override>& overrides = {});

}  // namespace hexapod::io
