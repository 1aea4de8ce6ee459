#include "hexapod/io/ring_loads_report.hpp"

#include <optional>
#include <sstream>
#include <vector>

#include "hexapod/core/units.hpp"
#include "hexapod/io/format.hpp"
#include "hexapod/io/markdown_table.hpp"
#include "hexapod/io/text_wrap.hpp"

namespace hexapod::io {
namespace {

using nlohmann::json;

constexpr const char* kConvention =
    "leg i carries F_i along its unit vector n_i (fixed-ring joint to motion-ring joint; + = "
    "compression): +F_i n_i on the motion ring, -F_i n_i on the fixed ring; a pair's resultant is "
    "the sum over its two legs, its couple the moment of the two about their joints' midpoint";
constexpr const char* kPairing =
    "the two joints of the ring nearest each other, then the nearest two of the other four, then "
    "the last two";
constexpr const char* kComponents =
    "the resultant at its worst: radial (from the ring's axis out to the pair), tangential (axis x "
    "radial), axial (the ring's normal)";
constexpr const char* kNoMass = "needs payload.mass";

std::optional<double> weight_of(const Design& design) {
  if (!design.payload.mass) return std::nullopt;
  return *design.payload.mass * units::kStandardGravity;
}

std::string legs_text(const InsertionPairLoad& p) {
  return std::to_string(p.legs[0] + 1) + "," + std::to_string(p.legs[1] + 1);
}

json scaled(double per_weight, const std::optional<double>& weight) {
  return weight ? json(per_weight * *weight) : json(nullptr);
}

json pair_json(const InsertionPairLoad& p, const std::optional<double>& weight) {
  const Vec3<double>& c = p.components_per_weight;
  return {{"legs", {p.legs[0] + 1, p.legs[1] + 1}},
          {"separation_mm", p.separation / units::kMm},
          {"worst_per_weight", p.worst_per_weight},
          {"worst_force_N", scaled(p.worst_per_weight, weight)},
          {"theta_deg", degrees(p.theta)},
          {"gamma_deg", turn_degrees(p.gamma)},
          {"radial_per_weight", c[0]},
          {"tangential_per_weight", c[1]},
          {"axial_per_weight", c[2]},
          {"radial_N", scaled(c[0], weight)},
          {"tangential_N", scaled(c[1], weight)},
          {"axial_N", scaled(c[2], weight)},
          {"worst_couple_per_weight_m", p.worst_couple_per_weight},
          {"worst_couple_Nm", scaled(p.worst_couple_per_weight, weight)},
          {"couple_theta_deg", degrees(p.couple_theta)},
          {"couple_gamma_deg", turn_degrees(p.couple_gamma)}};
}

// One row's cells: the components and the couple in N (N m) with a weight, per unit weight
// without.
std::vector<std::string> row_cells(const char* ring, const InsertionPairLoad& p,
                                   const std::optional<double>& weight) {
  const double scale = weight ? *weight : 1;
  const int decimals = weight ? 0 : 4;
  const Vec3<double>& c = p.components_per_weight;
  return {ring,
          legs_text(p),
          fixed(p.separation / units::kMm, 1),
          fixed(p.worst_per_weight, 4),
          weight ? fixed(p.worst_per_weight * *weight, 0) : "n/a",
          fixed(degrees(p.theta), 2),
          turn_degrees_text(p.gamma, 2),
          fixed(c[0] * scale, decimals),
          fixed(c[1] * scale, decimals),
          fixed(c[2] * scale, decimals),
          fixed(p.worst_couple_per_weight * scale, decimals)};
}

std::vector<std::string> header_cells(bool with_weight) {
  const std::string per = with_weight ? " N" : "/w";
  return {"ring",
          "legs",
          "gap mm",
          "|f|/w",
          "|f| N",
          "theta",
          "gamma",
          "radial" + per,
          "tang." + per,
          "axial" + per,
          with_weight ? "|M| N m" : "|M|/w m"};
}

template <typename F>
void for_each_pair(const RingLoads& loads, const F& f) {
  for (const InsertionPairLoad& p : loads.fixed) f("fixed", p);
  for (const InsertionPairLoad& p : loads.motion) f("motion", p);
}

std::string weight_words(const std::optional<double>& weight) {
  return weight ? "payload weight " + fixed(*weight, 0) + " N"
                : std::string("forces in N: n/a (") + kNoMass + ")";
}

}  // namespace

std::string ring_loads_text(const Design& design, const RingLoads& loads) {
  const std::optional<double> weight = weight_of(design);
  std::ostringstream out;
  out << "\nRing loads: the force each pair of insertion points puts on its ring (note Section 6)\n"
      << wrap_text(std::string(kConvention) + "; pairs: " + kPairing + "; " + kComponents +
                       "; worst over the orientations above (theta, gamma in deg); " +
                       weight_words(weight),
                   "  ", "    ");
  constexpr int kWidths[] = {7, 6, 8, 8, 9, 8, 8, 10, 10, 10, 10};
  const auto print = [&](const std::vector<std::string>& cells) {
    out << "  " << pad_right(cells[0], kWidths[0]) << pad_right(cells[1], kWidths[1]);
    for (size_t k = 2; k < cells.size(); ++k) out << pad_left(cells[k], kWidths[k]);
    out << '\n';
  };
  print(header_cells(weight.has_value()));
  for_each_pair(loads, [&](const char* ring, const InsertionPairLoad& p) {
    print(row_cells(ring, p, weight));
  });
  return out.str();
}

void add_ring_loads_json(const Design& design, const RingLoads& loads, json& report) {
  const std::optional<double> weight = weight_of(design);
  json fixed_ring = json::array(), motion_ring = json::array();
  for (const InsertionPairLoad& p : loads.fixed) fixed_ring.push_back(pair_json(p, weight));
  for (const InsertionPairLoad& p : loads.motion) motion_ring.push_back(pair_json(p, weight));
  report["ring_loads"] = {{"convention", kConvention},
                          {"pairing", kPairing},
                          {"components", kComponents},
                          {"weight_N", weight ? json(*weight) : json(nullptr)},
                          {"not_in_N", weight ? json(nullptr) : json(kNoMass)},
                          {"fixed", fixed_ring},
                          {"motion", motion_ring}};
}

std::string ring_loads_markdown(const Design& design, const RingLoads& loads) {
  const std::optional<double> weight = weight_of(design);
  std::ostringstream out;
  out << "## Ring loads\n\n"
      << "The force each pair of insertion points puts on its ring (note Section 6: pairs "
         "minimize the moments on the rings). "
      << kConvention << ". Pairs: " << kPairing << ". Components: " << kComponents
      << ". |f|: the resultant's worst magnitude over the orientations, at theta and gamma "
         "[deg]; |M|: the couple's worst; gap: the distance between the pair's joints. "
      << weight_words(weight) << ".\n\n";
  markdown_header(out, header_cells(weight.has_value()));
  for_each_pair(loads, [&](const char* ring, const InsertionPairLoad& p) {
    markdown_row(out, row_cells(ring, p, weight));
  });
  out << "\n";
  return out.str();
}

}  // namespace hexapod::io
