// Laser-tracker metrology (CSV): per pose the positions of the targets the tracker sights, in its
// own frame, and the six leg readings (calibration/target_measurement.hpp), that `hexapod
// calibrate` fits with the target bundle and `hexapod simulate-metrology --targets` writes. The
// format, column by column, with its rules and limits: docs/formats.md, "Laser-tracker targets
// (CSV)"; the comment, quoting and number rules are those of the pose form (io/csv_reader.hpp).
//
// The reader returns the rows in file order, in SI (m). @throws io::InputError naming the place,
// lines and columns 1-based: "FILE:LINE: column NAME (column K): message" for a cell,
// "FILE:LINE: message" for a row or the header, "FILE: message" for the whole file.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "hexapod/calibration/target_measurement.hpp"
#include "hexapod/io/metrology_csv.hpp"

namespace hexapod::io {

struct TargetRow {
  std::string pose_id;
  int line = 0;  // 1-based line in the file; 0 for data not read from a file
};

struct TargetData {
  std::string source;  // the file as given
  std::vector<TargetRow> rows;
  std::vector<TargetMeasurement> measurements;  // one per row
  int platform_targets = 0, base_targets = 0;   // T1..Tn, B1..Bm
  // What the reading columns count and their unit's symbol, as in the pose form (MetrologyData).
  ReadingUnit reading_unit = ReadingUnit::kLength;
  std::string reading_symbol = "mm";
  MetrologyColumn reading_column;
};

// True when the first line that is not blank or a comment names a target column (T1_x_mm, ...):
// the text is of this form, not the pose form.
bool is_target_csv(std::string_view text);

// Reads the file through io/input_file.hpp (a regular file of at most kMaxCsvBytes) and at most
// kMaxPoses data rows; at most kMaxTargets targets of each kind (io/input_limits.hpp).
TargetData read_target_file(const std::string& path);

// `display_name` names the text in messages and becomes the data's source.
TargetData read_target_text(const std::string& text, const std::string& display_name);

// The data in the canonical form: each of `header_comments` as '#' lines, then pose_id, the
// targets' T<j>_x_mm, T<j>_y_mm, T<j>_z_mm, the base targets' B<m>_..., L1_mm..L6_mm (the
// readings in the data's reading_symbol: L1_rev, ..., L1_count, ...), weight,
// with 15 significant digits (each value to 5e-15 relative) and empty cells where a target was
// not sighted.
std::string target_csv(const TargetData& data, const std::vector<std::string>& header_comments);

// Measurements as rows named by generated_pose_id (line 0), with readings in the unit of
// `readings` (a design's).
TargetData target_data(const std::string& source, const std::vector<TargetMeasurement>& measured,
                       const LegReadings& readings);

// Throws InputError unless the data's readings count what the design's do, as the pose form's
// check_reading_unit does.
void check_reading_unit(const TargetData& data, const LegReadings& design_readings,
                        const std::string& design_origin);

// The rows as the calibrate report names them (io/calibration_report.hpp), with the poses the
// target bundle found (base frame), one per row.
MetrologyData tracked_metrology_data(const TargetData& data,
                                     const std::vector<Pose<double>>& base_T_platform);

}  // namespace hexapod::io
