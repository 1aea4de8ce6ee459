// hexapod fk [CONFIG]: the pose, about a reference point, that gives six leg lengths (Newton from
// the nominal pose: analysis/reference_pose.hpp), reported by io/kinematics_report.hpp. A failure
// is reported, never a wrong pose.
#include <iostream>
#include <memory>
#include <sstream>

#include "hexapod/analysis/reference_pose.hpp"
#include "hexapod/cli/commands.hpp"
#include "hexapod/cli/design_options.hpp"
#include "hexapod/cli/run_record.hpp"
#include "hexapod/io/input_error.hpp"
#include "hexapod/io/kinematics_report.hpp"
#include "hexapod/io/quantity.hpp"

namespace hexapod::cli {
namespace {

struct FkOptionsCli {
  DesignOptions design;
  std::string reference = "motion_plate";
  std::string lengths;
  std::string changes;
  bool json = false;
};

// "682.2mm, 682.3 mm, ..." -> six SI lengths.
Vec6<double> six_lengths(const std::string& option, const std::string& text) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  if (items.size() != kLegs)
    throw io::InputError(option + " " + text + ": expected 6 comma-separated lengths, got " +
                         std::to_string(items.size()));
  Vec6<double> out;
  for (int i = 0; i < kLegs; ++i)
    out[i] = option_quantity(option + " (leg " + std::to_string(i + 1) + ")", items[i],
                             static_cast<int>(io::Dimension::kLength));
  return out;
}

int run_fk(const FkOptionsCli& o) {
  const LoadedDesign loaded = load_design(o.design);
  if (o.lengths.empty() == o.changes.empty())
    throw io::InputError("fk: give exactly one of --lengths and --changes");
  const bool changes = o.lengths.empty();
  const DisplacementForLengths fk = displacement_for_lengths(
      loaded.design.geometry, reference_point(o.reference),
      changes ? six_lengths("--changes", o.changes) : six_lengths("--lengths", o.lengths), changes);
  if (fk.fk.status != FkStatus::kConverged)
    throw io::InputError(std::string("fk: no pose found for these leg lengths: ") +
                         fk_status_message(fk.fk.status) + " (after " +
                         std::to_string(fk.fk.iterations) + " iterations)");
  const io::KinematicsContext context{loaded.origin, reference_point(o.reference),
                                      this_run({loaded.input}, o.design.overrides)};
  if (o.json)
    std::cout << io::fk_json(loaded.design, fk, context).dump(2) << '\n';
  else
    std::cout << io::fk_text(loaded.design, fk, context);
  return 0;
}

}  // namespace

void setup_fk(CLI::App& app, Command* command) {
  auto options = std::make_shared<FkOptionsCli>();
  CLI::App* sub = app.add_subcommand(
      "fk",
      "Forward kinematics: the pose about a reference point that gives six leg lengths.\n"
      "Example: hexapod fk --reference focal_plane --changes 10um,0um,0um,0um,0um,0um");
  add_design_options(*sub, options->design);
  add_reference_option(*sub, options->reference);
  sub->add_option("--lengths", options->lengths,
                  "six absolute leg lengths with units, comma-separated (e.g. 682.2mm,...)");
  sub->add_option("--changes", options->changes,
                  "six leg-length changes from the nominal pose with units (e.g. 10um,0um,...)");
  sub->add_flag("--json", options->json, "print JSON");
  sub->callback([options, command] { *command = [options] { return run_fk(*options); }; });
}

}  // namespace hexapod::cli
