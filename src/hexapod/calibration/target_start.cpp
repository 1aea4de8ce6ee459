#include "hexapod/calibration/target_start.hpp"

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "hexapod/core/forward_kinematics.hpp"
#include "hexapod/core/leg_readings.hpp"
#include "hexapod/core/rigid_fit.hpp"

namespace hexapod {
namespace {

std::string pose_name(std::size_t k) { return "pose " + std::to_string(k + 1); }
std::string target_name(std::size_t j) { return "target T" + std::to_string(j + 1); }

// The pose that maps the known targets among those seen at `m` onto their measured positions;
// nullopt with fewer than three, or collinear ones.
std::optional<Pose<double>> fit_pose(const std::vector<std::optional<Vec3<double>>>& known,
                                     const TargetMeasurement& m) {
  std::vector<Vec3<double>> from, to;
  for (std::size_t j = 0; j < known.size(); ++j) {
    if (!known[j] || !m.platform_tracker[j]) continue;
    from.push_back(*known[j]);
    to.push_back(*m.platform_tracker[j]);
  }
  return rigid_fit(from, to);
}

// Poses in frame F (the survey's platform frame, or that of the first pose's targets) and the
// targets in F.
struct PlacedPoses {
  std::vector<Pose<double>> tracker_T_f;
  std::vector<Vec3<double>> targets_f;
};

PlacedPoses place_surveyed(const std::vector<TargetMeasurement>& data,
                           const std::vector<Vec3<double>>& survey) {
  const std::vector<std::optional<Vec3<double>>> known(survey.begin(), survey.end());
  PlacedPoses out{{}, survey};
  for (std::size_t k = 0; k < data.size(); ++k) {
    const std::optional<Pose<double>> pose = fit_pose(known, data[k]);
    if (!pose)
      throw std::invalid_argument(pose_name(k) +
                                  " sees fewer than three targets, or only targets on one line: "
                                  "its pose cannot be found");
    out.tracker_T_f.push_back(*pose);
  }
  return out;
}

// Each pose placed from three or more targets placed before it, each new target from its pose,
// until every pose is placed; then every target re-estimated from all its sightings and every
// pose re-fitted to them.
PlacedPoses place_estimated(const std::vector<TargetMeasurement>& data, int targets) {
  std::vector<std::optional<Vec3<double>>> known(targets);
  std::vector<std::optional<Pose<double>>> placed(data.size());
  placed[0] = Pose<double>();
  for (int j = 0; j < targets; ++j) known[j] = data[0].platform_tracker[j];
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t k = 1; k < data.size(); ++k) {
      if (placed[k]) continue;
      placed[k] = fit_pose(known, data[k]);
      if (!placed[k]) continue;
      progress = true;
      const Pose<double> f_T_tracker = placed[k]->inverse();
      for (int j = 0; j < targets; ++j)
        if (!known[j] && data[k].platform_tracker[j])
          known[j] = f_T_tracker * *data[k].platform_tracker[j];
    }
  }
  for (std::size_t k = 0; k < data.size(); ++k)
    if (!placed[k])
      throw std::invalid_argument(pose_name(k) +
                                  " sees fewer than three targets that other poses place (or "
                                  "only targets on one line): its pose cannot be found");
  PlacedPoses out;
  out.targets_f.assign(targets, Vec3<double>::Zero());
  std::vector<int> seen(targets, 0);
  for (std::size_t k = 0; k < data.size(); ++k) {
    const Pose<double> f_T_tracker = placed[k]->inverse();
    for (int j = 0; j < targets; ++j) {
      if (!data[k].platform_tracker[j]) continue;
      out.targets_f[j] += f_T_tracker * *data[k].platform_tracker[j];
      ++seen[j];
    }
  }
  std::vector<std::optional<Vec3<double>>> mean(targets);
  for (int j = 0; j < targets; ++j) {
    if (seen[j] == 0) throw std::invalid_argument(target_name(j) + " is never seen");
    out.targets_f[j] /= seen[j];
    mean[j] = out.targets_f[j];
  }
  for (const TargetMeasurement& m : data) out.tracker_T_f.push_back(*fit_pose(mean, m));
  return out;
}

// Forward kinematics of each pose's readings on the nominal model; nullopt where it fails.
std::vector<std::optional<Pose<double>>> nominal_poses(const Geometry<double>& nominal,
                                                       const LegReadings& readings,
                                                       const std::vector<TargetMeasurement>& data) {
  std::vector<std::optional<Pose<double>>> poses;
  bool any = false;
  for (const TargetMeasurement& m : data) {
    const FkResult<double> fk = forward_kinematics(
        nominal, leg_lengths_from_readings(readings, m.readings), nominal.base_T_platform_nominal);
    poses.push_back(fk.status == FkStatus::kConverged ? std::optional(fk.pose) : std::nullopt);
    any = any || poses.back().has_value();
  }
  if (!any)
    throw std::invalid_argument(
        "forward kinematics of the nominal model fails at every pose: the readings do not fit "
        "the design, and the tracker frame cannot be started without base targets");
  return poses;
}

// tracker_T_base from the base targets' surveyed positions and their sightings.
Pose<double> tracker_from_base_targets(const std::vector<TargetMeasurement>& data,
                                       const std::vector<Vec3<double>>& base) {
  std::vector<Vec3<double>> from, to;
  for (const TargetMeasurement& m : data)
    for (std::size_t c = 0; c < base.size(); ++c)
      if (m.base_tracker[c]) {
        from.push_back(base[c]);
        to.push_back(*m.base_tracker[c]);
      }
  const std::optional<Pose<double>> fit = rigid_fit(from, to);
  if (!fit)
    throw std::invalid_argument(
        "the base targets seen are fewer than three or on one line: they cannot fix the tracker "
        "frame");
  return *fit;
}

// base_T_tracker = rigid_fit(T_k V b_i -> B_k b_i) over the poses forward kinematics solves.
Pose<double> frame_from_poses(const Geometry<double>& nominal,
                              const std::vector<Pose<double>>& tracker_T_f,
                              const Pose<double>& f_T_platform,
                              const std::vector<std::optional<Pose<double>>>& base_T_platform) {
  std::vector<Vec3<double>> from, to;
  for (std::size_t k = 0; k < tracker_T_f.size(); ++k) {
    if (!base_T_platform[k]) continue;
    for (int i = 0; i < kLegs; ++i) {
      from.push_back(tracker_T_f[k] * (f_T_platform * nominal.b_platform[i]));
      to.push_back(*base_T_platform[k] * nominal.b_platform[i]);
    }
  }
  return *rigid_fit(from, to);  // the six joints of a pose are never collinear
}

// F_T_platform = rigid_fit(b_i -> T_k^-1 base_T_tracker^-1 B_k b_i).
Pose<double> platform_in_f(const Geometry<double>& nominal,
                           const std::vector<Pose<double>>& tracker_T_f,
                           const Pose<double>& base_T_tracker,
                           const std::vector<std::optional<Pose<double>>>& base_T_platform) {
  std::vector<Vec3<double>> from, to;
  const Pose<double> tracker_T_base = base_T_tracker.inverse();
  for (std::size_t k = 0; k < tracker_T_f.size(); ++k) {
    if (!base_T_platform[k]) continue;
    const Pose<double> f_T_base = tracker_T_f[k].inverse() * tracker_T_base;
    for (int i = 0; i < kLegs; ++i) {
      from.push_back(nominal.b_platform[i]);
      to.push_back(f_T_base * (*base_T_platform[k] * nominal.b_platform[i]));
    }
  }
  return *rigid_fit(from, to);
}

Vec3<double> rotation_vector(const Mat3<double>& r) {
  const Eigen::AngleAxisd turn(r);
  return turn.angle() * turn.axis();
}

// The smallest turn about a second axis that the hand-eye solution takes as one: 1e-5 rad (2
// arcsec), a thousand times what a tracker's rounding and noise-free Horn fits leave (~1e-14),
// and far below the turns a calibration makes (~1e-2).
constexpr double kSmallestTurn = 1e-5;  // rad

// The relative turns' rotation vectors span two axes by more than kSmallestTurn (rms).
bool turns_about_two_axes(const std::vector<Vec3<double>>& turns) {
  Eigen::MatrixXd stacked(turns.size(), 3);
  for (std::size_t k = 0; k < turns.size(); ++k) stacked.row(k) = turns[k].transpose();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(stacked);
  return svd.singularValues()[1] / std::sqrt(static_cast<double>(turns.size())) > kSmallestTurn;
}

// The hand-eye solution X of A_k X = X C_k (module header): the base_T_tracker that turns the
// poses' motions seen by the tracker into those forward kinematics gives.
Pose<double> hand_eye(const std::vector<Pose<double>>& tracker_T_f,
                      const std::vector<std::optional<Pose<double>>>& base_T_platform) {
  std::size_t r = 0;
  while (!base_T_platform[r]) ++r;  // nominal_poses guarantees one
  std::vector<Vec3<double>> from, to;
  std::vector<Pose<double>> a, c;
  for (std::size_t k = 0; k < tracker_T_f.size(); ++k) {
    if (k == r || !base_T_platform[k]) continue;
    a.push_back(*base_T_platform[k] * base_T_platform[r]->inverse());
    c.push_back(tracker_T_f[k] * tracker_T_f[r].inverse());
    // Each vector and its opposite: the centroids are zero and the fit is a pure rotation.
    for (const double sign : {1.0, -1.0}) {
      from.push_back(sign * rotation_vector(c.back().rotation));
      to.push_back(sign * rotation_vector(a.back().rotation));
    }
  }
  const std::optional<Pose<double>> turn = rigid_fit(from, to);
  if (!turn || !turns_about_two_axes(from))
    throw std::invalid_argument(
        "the poses do not turn the platform about two axes: without a survey of the targets or "
        "base targets the tracker frame cannot be found");
  Pose<double> x;
  x.rotation = turn->rotation;
  Eigen::MatrixXd lhs(3 * a.size(), 3);
  Eigen::VectorXd rhs(3 * a.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    lhs.block<3, 3>(3 * k, 0) = a[k].rotation - Mat3<double>::Identity();
    rhs.segment<3>(3 * k) = x.rotation * c[k].translation - a[k].translation;
  }
  x.translation = lhs.colPivHouseholderQr().solve(rhs);
  return x;
}

}  // namespace

TargetStart target_start(const Geometry<double>& nominal, const LegReadings& readings,
                         const std::vector<TargetMeasurement>& data, const TargetSurvey& survey) {
  if (data.empty()) throw std::invalid_argument("the data has no measured poses");
  const int targets = static_cast<int>(data[0].platform_tracker.size());
  const bool surveyed = !survey.platform.empty();
  const PlacedPoses placed =
      surveyed ? place_surveyed(data, survey.platform) : place_estimated(data, targets);
  TargetStart start;
  const bool base_targets = !survey.base.empty();
  std::vector<std::optional<Pose<double>>> fk;
  if (!base_targets || !surveyed) fk = nominal_poses(nominal, readings, data);
  Pose<double> f_T_platform;  // identity with a survey
  if (base_targets) {
    start.base_T_tracker = tracker_from_base_targets(data, survey.base).inverse();
    if (!surveyed)
      f_T_platform = platform_in_f(nominal, placed.tracker_T_f, start.base_T_tracker, fk);
  } else if (surveyed) {
    start.base_T_tracker = frame_from_poses(nominal, placed.tracker_T_f, f_T_platform, fk);
  } else {
    // B_k = base_T_tracker T_k F_T_platform: the motions relative to pose r are conjugate by
    // base_T_tracker alone, which the hand-eye solution gives; F_T_platform follows.
    start.base_T_tracker = hand_eye(placed.tracker_T_f, fk);
    f_T_platform = platform_in_f(nominal, placed.tracker_T_f, start.base_T_tracker, fk);
  }
  const Pose<double> platform_T_f = f_T_platform.inverse();
  for (const Pose<double>& t : placed.tracker_T_f)
    start.tracker_T_platform.push_back(t * f_T_platform);
  for (const Vec3<double>& t : placed.targets_f) start.targets_platform.push_back(platform_T_f * t);
  return start;
}

}  // namespace hexapod
