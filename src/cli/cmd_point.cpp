// `steadyturn point`: one steady turn at a given roll and steer angle
// (MODEL.md §6), as a table for people, JSON or CSV; with --all, also every
// other root found there and why it is not the answer
// (solver/root_listing.hpp).

#include <memory>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "cli/precision_option.hpp"
#include "cli/vehicle_options.hpp"
#include "io/angle_limits.hpp"
#include "io/grid_spec.hpp"
#include "io/input_error.hpp"
#include "io/tir_range_report.hpp"
#include "io/number_text.hpp"
#include "io/output_file.hpp"
#include "io/point_format.hpp"
#include "io/root_format.hpp"
#include "io/units.hpp"
#include "solver/point_solver.hpp"
#include "solver/root_listing.hpp"

namespace steadyturn::cli {
namespace {

struct PointOptions {
    VehicleOptions vehicle;
    std::string roll;
    std::string steer;
    std::string format = "table";
    std::string output;
    int digits = io::kDefaultSignificantDigits;
    bool all = false;
};

double single_angle_rad(const std::string& text, const char* option) {
    const std::vector<double> values = io::parse_list(text, option, io::kAngleRule_deg);
    if (values.size() != 1) throw io::InputError(std::string(option) + ": expected one angle in degrees, got '" + text + "'");
    return io::deg_to_rad(values.front());
}

void run_point_command(const PointOptions& options) {
    const io::PointFormat format = io::parse_point_format(options.format);
    const double roll = single_angle_rad(options.roll, "--roll");
    const double steer = single_angle_rad(options.steer, "--steer");
    const io::LoadedVehicle loaded = load_vehicle(options.vehicle);
    if (options.all) {
        const solver::RootListing listing = solver::list_roots(loaded.vehicle, roll, steer);
        io::check_tir_ranges(loaded, listing.answer);
        io::write_output(options.output,
                         [&](std::ostream& out) { io::write_root_listing(out, listing, format, options.digits); });
        return;
    }
    const solver::PointResult p = solver::solve_point(loaded.vehicle, roll, steer);
    io::check_tir_ranges(loaded, p);
    io::write_output(options.output, [&](std::ostream& out) { io::write_point(out, p, format, {}, options.digits); });
}

}  // namespace

void register_point_command(CLI::App& app) {
    auto options = std::make_shared<PointOptions>();
    CLI::App* cmd = app.add_subcommand("point", "Solve one steady turn at a roll and steer angle");
    add_vehicle_options(*cmd, options->vehicle);
    cmd->add_option("--roll", options->roll, "roll angle in degrees, positive leaning right")->required();
    cmd->add_option("--steer", options->steer, "steer angle in degrees, positive turning right")->required();
    cmd->add_option("--format", options->format, "table | json | csv")->capture_default_str();
    cmd->add_option("-o,--output", options->output, "write to this file (default: standard output)");
    cmd->add_flag("--all", options->all,
                  "also list every other root found at this roll and steer, each with why it is not the answer");
    add_precision_option(*cmd, options->digits, "15");
    cmd->callback([options] { run_point_command(*options); });
}

}  // namespace steadyturn::cli
