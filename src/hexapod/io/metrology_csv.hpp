// Metrology data (CSV): the measured poses and leg readings that `hexapod calibrate` fits the joint
// geometry and the reading offsets and gains to. The format, column by column, with its comment,
// quoting and number rules and its limits: docs/formats.md, "Metrology data (CSV)".
//
// The readers return the rows in file order, in SI (m, rad). @throws io::InputError naming the
// place, lines and columns 1-based: "FILE:LINE: column NAME (column K): message" for a cell,
// "FILE:LINE: message" for a row or the header, "FILE: message" for the whole file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hexapod/calibration/measurement.hpp"
#include "hexapod/core/geometry.hpp"
#include "hexapod/core/types.hpp"
#include "hexapod/io/orientation_conventions.hpp"

namespace hexapod::io {

// The largest |1 - |q|| accepted for an orientation quaternion: values written with 9 or more
// significant digits are within 1e-8; a larger deviation is a wrong or truncated quaternion.
inline constexpr double kUnitQuaternionTolerance = 1e-6;

struct MetrologyRow {
  std::string pose_id;
  int line = 0;                  // 1-based line in the file
  Pose<double> base_T_platform;  // SI (m); R from the angles or the quaternion
  // The orientation columns as read, SI: (rx, ry, rz, 0) in rad or (qw, qx, qy, qz) by name.
  Eigen::Vector4d orientation_values = Eigen::Vector4d::Zero();
  Vec6<double> readings = Vec6<double>::Zero();  // leg readings in m, as the instrument reports
  double weight = 1;
};

struct MetrologyData {
  std::string source;  // the file as given
  std::vector<MetrologyRow> rows;
  std::string orientation_columns;  // as found: "rx_deg,ry_deg,rz_deg" (or _rad, _arcsec) or
                                    // "qw,qx,qy,qz"
  OrientationForm orientation_form = OrientationForm::kAngles;
};

// Reads the file through io/input_file.hpp (a regular file of at most kMaxCsvBytes) and at most
// kMaxPoses data rows (io/input_limits.hpp).
MetrologyData read_metrology_file(const std::string& path);

// `display_name` names the text in messages and becomes the data's source.
MetrologyData read_metrology_text(const std::string& text, const std::string& display_name);

// True if `name` is a column of the format ("x_mm", "qw", "L6_um", ...).
bool is_metrology_column(std::string_view name);

// The data in the canonical form: each of `header_comments` as a '#' line (a comment with several
// lines gives several), then pose_id,x_mm,y_mm,z_mm,rx_deg,ry_deg,rz_deg,L1_mm,...,L6_mm,weight
// with 15 significant digits (each value to 5e-15 relative), so that reading it back gives the
// poses and readings to 1e-12 m and 1e-12 rad. The angles are those of tip_tilt_twist_angles
// (|ry| <= 90 deg); ry is exact to about 1e-16 / cos(ry), so within 1e-4 rad of +-90 deg, where
// Rx Ry Rz is singular, the round trip is coarser than that.
std::string metrology_csv(const MetrologyData& data,
                          const std::vector<std::string>& header_comments);

// The rows as the fit takes them: pose, readings and weight.
std::vector<Measurement> metrology_measurements(const MetrologyData& data);

// The same with each row's rotation read from its orientation columns under `convention` (one of
// the data's form: io/orientation_conventions.hpp). @throws std::invalid_argument for a
// convention of the other form.
std::vector<Measurement> measurements_under(const MetrologyData& data,
                                            OrientationConvention convention);

// The data under each of alternative_conventions(data.orientation_form), in that order.
std::vector<std::vector<Measurement>> alternative_measurements(const MetrologyData& data);

// "P1" for index 0, "P2", ...: the pose ids of the data the tool writes.
std::string generated_pose_id(std::size_t index);

// Measurements as rows named by generated_pose_id (line 0: not read from a file), their
// orientation values the angles of tip_tilt_twist_angles.
MetrologyData metrology_data(const std::string& source, const std::vector<Measurement>& measured);

}  // namespace hexapod::io
