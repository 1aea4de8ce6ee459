// Metrology data (CSV): the measured poses and leg readings that `hexapod calibrate` fits the joint
// geometry and the reading offsets and gains to. The format, column by column, with its comment,
// quoting and number rules and its limits: docs/formats.md, "Metrology data (CSV)"; the rules
// both forms share are read by io/csv_reader.hpp, the reader of this form and the target form's.
//
// The readers return the rows in file order, in SI (m, rad; the readings in their own unit, m for a
// length, rev or count: io/reading_units.hpp). @throws io::InputError naming the
// place, lines and columns 1-based: "FILE:LINE: column NAME (column K): message" for a cell,
// "FILE:LINE: message" for a row or the header, "FILE: message" for the whole file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hexapod/calibration/measurement.hpp"
#include "hexapod/core/design.hpp"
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
  // The orientation columns as read, SI: (rx, ry, rz, 0) or (phi, theta, gamma, 0) in rad, or
  // (qw, qx, qy, qz) by name.
  Eigen::Vector4d orientation_values = Eigen::Vector4d::Zero();
  // The leg readings as the instrument reports them, in the reading unit: m for a length, rev
  // or count.
  Vec6<double> readings = Vec6<double>::Zero();
  double weight = 1;
};

// Where a column was found, for messages: its name, 1-based column number and line.
struct MetrologyColumn {
  std::string name;
  int column = 0;
  int line = 0;
};

struct MetrologyData {
  std::string source;  // the file as given
  std::vector<MetrologyRow> rows;
  std::string orientation_columns;  // as found: "rx_deg,ry_deg,rz_deg" (or _rad, _arcsec),
                                    // "qw,qx,qy,qz" or "phi_deg,theta_deg,gamma_deg"
  OrientationForm orientation_form = OrientationForm::kAngles;
  // What the reading columns count and their unit's symbol as the columns name it ("mm", "um",
  // "m", "rev", "count": io/reading_units.hpp); the first of them as found (empty name when the
  // data was not read from a file).
  ReadingUnit reading_unit = ReadingUnit::kLength;
  std::string reading_symbol = "mm";
  MetrologyColumn reading_column;
  // The poses were found from sighted targets (laser-tracker data, io/target_csv.hpp), not read:
  // they have no orientation columns.
  bool poses_from_targets = false;
};

// Reads the file through io/input_file.hpp (a regular file of at most kMaxCsvBytes) and at most
// kMaxPoses data rows (io/input_limits.hpp).
MetrologyData read_metrology_file(const std::string& path);

// `display_name` names the text in messages and becomes the data's source.
MetrologyData read_metrology_text(const std::string& text, const std::string& display_name);

// True if `name` is a column of the format ("x_mm", "qw", "L6_um", ...).
bool is_metrology_column(std::string_view name);

// The data in the canonical form: each of `header_comments` as a '#' line (a comment with several
// lines gives several), then pose_id,x_mm,y_mm,z_mm,ORIENTATION,L1_mm,...,L6_mm,weight (the
// readings in the data's reading_symbol: L1_rev, ..., L1_um, ...) with 15 significant digits
// (each value to 5e-15 relative), so that reading it back gives the poses and readings to 1e-12 m
// and 1e-12 rad. ORIENTATION is the data's orientation_form in its documented convention
// (orientation_values): rx_deg,ry_deg,rz_deg, qw,qx,qy,qz or phi_deg,theta_deg,gamma_deg. The
// angles' round trip is coarser near their singular poses: ry within 1e-4 rad of +-90 deg (exact
// to about 1e-16 / cos(ry)), theta within 1e-4 rad of 0 or 180 deg (phi and gamma to about
// 1e-16 / sin(theta); at theta = 0 exactly gamma is 0 and phi carries phi + gamma).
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

// Measurements as rows named by generated_pose_id (line 0: not read from a file), with readings in
// the unit of `readings` (a design's), their orientation values those of `form`
// (orientation_values).
MetrologyData metrology_data(const std::string& source, const std::vector<Measurement>& measured,
                             const LegReadings& readings,
                             OrientationForm form = OrientationForm::kAngles);

// Throws InputError unless the data's readings count what the design's do (lengths, revolutions or
// counts), naming the data's reading column and the design (`design_origin`, its file).
void check_reading_unit(const MetrologyData& data, const LegReadings& design_readings,
                        const std::string& design_origin);

}  // namespace hexapod::io
