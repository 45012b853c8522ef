// `steadyturn sweep`: the trims (or maps) of every variant of a full
// factorial of parameters (docs/sweep.md): seed 001 Figures 16-18 at points
// A and B with the front camber stiffness ±10 %, as one table.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/precision_option.hpp"
#include "cli/limits.hpp"
#include "cli/vehicle_options.hpp"
#include "io/angle_limits.hpp"
#include "io/file_hash.hpp"
#include "io/grid_spec.hpp"
#include "io/input_error.hpp"
#include "io/map_csv.hpp"
#include "io/map_stream.hpp"
#include "io/number_text.hpp"
#include "io/output_file.hpp"
#include "io/point_columns.hpp"
#include "io/point_format.hpp"
#include "io/sweep_axis.hpp"
#include "io/text_table.hpp"
#include "io/trim_format.hpp"
#include "io/trim_target.hpp"
#include "io/units.hpp"
#include "solver/map_solver.hpp"
#include "io/stability_format.hpp"
#include "solver/trim.hpp"
#include "dynamics/modes.hpp"
#include "dynamics/relative_equilibrium.hpp"

namespace steadyturn::cli {
namespace {

// The trim's cells (io/trim_format.hpp) and the point's columns that the
// readable table shows after the parameters.
constexpr const char* kTableTrimCells[] = {"target", "trim_status", "trim_reason"};
constexpr const char* kTableColumns[] = {"roll_deg",      "steer_deg", "speed_kmh",       "radius_m", "lat_acc_g",
                                         "slip_diff_deg", "steer_torque_Nm", "drive_power_W", "status"};
// Marks the variant's label in an output pattern of --map.
constexpr std::string_view kPatternMark = "{}";

struct SweepOptions {
    VehicleOptions vehicle;
    std::vector<std::string> sets;
    std::vector<std::string> trims;
    std::string format = "csv";
    std::string output;
    bool map = false;
    std::string roll;
    std::string steer;
    int digits = io::kDefaultSignificantDigits;
    bool stability = false;  // with --trim: each trim's modes (MODEL.md §12)
    std::string control = "free";
};

using Variant = std::vector<io::Assignment>;

std::vector<io::LeadingCell> variant_cells(const Variant& variant) {
    std::vector<io::LeadingCell> cells;
    for (const io::Assignment& a : variant) cells.push_back({a.parameter.name, io::format_number(a.value)});
    return cells;
}

// "front.LKYC=0.9_rear.LKYC=1.1", for map file names; "base" without --set.
std::string variant_label(const Variant& variant) {
    std::string label;
    for (const io::Assignment& a : variant) {
        label += (label.empty() ? "" : "_") + a.parameter.name + "=" + io::format_number(a.value);
    }
    return label.empty() ? "base" : label;
}

// A leading cell for the table: text, and the variant's values, as they
// are; the trim's and the modes' numbers rounded for people
// (io/text_table.hpp) like the point's columns beside them.
std::string leading_text(const std::vector<io::LeadingCell>& cells, std::string_view name, bool as_given) {
    for (const io::LeadingCell& c : cells) {
        if (c.name == name) return c.is_text || as_given ? c.text : io::readable_cell(c.text);
    }
    throw std::logic_error("no leading cell " + std::string(name));
}

const io::Column& point_column(std::string_view name) {
    for (const io::Column& c : io::point_columns()) {
        if (c.name == name) return c;
    }
    throw std::logic_error("no point column " + std::string(name));
}

void write_trims(const SweepOptions& options, const io::VehicleVariants& variants,
                 const std::vector<Variant>& factorial) {
    std::vector<solver::TrimTarget> targets;
    for (const std::string& t : options.trims) targets.push_back(io::parse_trim_target(t, "--trim"));
    if (targets.empty()) throw io::InputError("sweep: give at least one --trim SPEED@RADIUS (or --map)");
    const bool table = options.format == "table";
    if (!table && options.format != "csv") {
        throw io::InputError("--format: expected csv or table, got '" + options.format + "'");
    }

    const dynamics::Control control = io::parse_control(options.control);
    std::vector<std::vector<io::LeadingCell>> leading;
    std::vector<solver::PointResult> points;
    for (const Variant& variant : factorial) {
        const io::LoadedVehicle loaded = variants.with(variant);
        if (options.stability) (void)dynamics::make_model(loaded.vehicle, control, 0.0, 0.0);  // refuses early
        for (const solver::TrimTarget& target : targets) {
            const solver::TrimResult t = solver::trim(loaded.vehicle, target);
            std::vector<io::LeadingCell> cells = variant_cells(variant);
            for (io::LeadingCell& c : io::trim_cells(t, options.digits)) cells.push_back(std::move(c));
            if (options.stability) {
                // The modes at this trim, after the trim's cells.
                dynamics::Spectrum spectrum;
                if (t.status == solver::TrimStatus::trimmed) {
                    const dynamics::RelativeEquilibrium eq =
                        dynamics::relative_equilibrium(loaded.vehicle, t.point, control);
                    spectrum = dynamics::spectrum(eq.model, eq.state);
                }
                const std::vector<std::string> summary = io::stability_summary_cells(spectrum);
                const auto names = io::stability_summary_columns();
                for (std::size_t k = 0; k < names.size(); ++k) {
                    cells.push_back({std::string(names[k]), summary[k], names[k] == "stable"});
                }
            }
            leading.push_back(std::move(cells));
            points.push_back(t.point);
        }
    }
    io::write_output(options.output, [&](std::ostream& out) {
        if (!table) {
            io::write_point_csv_header(out, leading.front());
            for (std::size_t k = 0; k < points.size(); ++k) {
                io::write_point_csv_row(out, points[k], leading[k], options.digits);
            }
            return;
        }
        io::TextTable text;
        for (const io::Assignment& a : factorial.front()) text.header.push_back(a.parameter.name);
        text.header.insert(text.header.end(), std::begin(kTableTrimCells), std::end(kTableTrimCells));
        if (options.stability) {
            for (std::string_view name : io::stability_summary_columns()) text.header.emplace_back(name);
        }
        const std::size_t leading_count = text.header.size();
        const std::size_t variant_count = factorial.front().size();
        text.header.insert(text.header.end(), std::begin(kTableColumns), std::end(kTableColumns));
        for (std::size_t k = 0; k < points.size(); ++k) {
            std::vector<std::string> row;
            for (std::size_t c = 0; c < text.header.size(); ++c) {
                row.push_back(c < leading_count ? leading_text(leading[k], text.header[c], c < variant_count)
                                                : io::readable_cell(io::cell(point_column(text.header[c]), points[k])));
            }
            text.rows.push_back(std::move(row));
        }
        io::write_text_table(out, text);
    });
}

std::vector<double> grid_rad(const std::string& text, const char* option) {
    if (text.empty()) throw io::InputError(std::string(option) + ": required with --map (degrees, start:end:step)");
    std::vector<double> values = io::parse_grid_values(text, option, io::kAngleRule_deg);
    for (double& value : values) value = io::deg_to_rad(value);
    return values;
}

// -o DIR: DIR/map_<variant>.csv; -o PATTERN with {}: the label in its place.
std::string map_path(const std::string& output, const Variant& variant) {
    const std::string label = variant_label(variant);
    const std::size_t mark = output.find(kPatternMark);
    if (mark != std::string::npos) {
        return output.substr(0, mark) + label + output.substr(mark + kPatternMark.size());
    }
    return (std::filesystem::path(output) / ("map_" + label + ".csv")).string();
}

void write_maps(const SweepOptions& options, const io::VehicleVariants& variants,
                const std::vector<Variant>& factorial) {
    if (!options.trims.empty()) throw io::InputError("--map: writes maps over --roll and --steer; drop --trim");
    if (options.stability) throw io::InputError("--stability: applies to --trim sweeps (for maps use `map --stability`)");
    if (options.output.empty()) {
        throw io::InputError("--map: give -o DIR (one map_<variant>.csv each) or -o PATTERN with {} for the variant");
    }
    if (options.output.find(kPatternMark) == std::string::npos && !std::filesystem::is_directory(options.output)) {
        throw io::InputError("-o '" + options.output + "': not a directory (and no {} for the variant's label)");
    }
    const solver::MapGrid grid =
        solver::MapGrid::roll_by_steer(grid_rad(options.roll, "--roll"), grid_rad(options.steer, "--steer"));
    check_map_limits(grid.roll_rad.size(), grid.steer_rad.size(), "--steer");
    for (const Variant& variant : factorial) io::check_output_path(map_path(options.output, variant));
    for (const Variant& variant : factorial) {
        const io::LoadedVehicle loaded = variants.with(variant);
        std::string command = "steadyturn sweep --map --bike " + options.vehicle.bike +
                              vehicle_command_words(options.vehicle) + " --roll " + options.roll + " --steer " +
                              options.steer;
        for (const io::Assignment& a : variant) command += " --set " + a.parameter.name + "=" + io::format_number(a.value);
        const io::MapProvenance provenance{
            command,
            {{"bike", loaded.file, io::file_fnv1a64_hex(loaded.file)},
             {"rear_tyre", loaded.rear_tyre_file, io::file_fnv1a64_hex(loaded.rear_tyre_file)},
             {"front_tyre", loaded.front_tyre_file, io::file_fnv1a64_hex(loaded.front_tyre_file)}}};
        const io::MapStreamOptions stream{provenance, options.digits, {}};
        io::write_output(map_path(options.output, variant), [&](std::ostream& out) {
            io::write_map_stream(out, loaded, grid, solver::MapOptions{}, stream);
        });
    }
}

void run_sweep_command(const SweepOptions& options) {
    std::vector<io::SweepAxis> axes;
    for (const std::string& s : options.sets) axes.push_back(io::parse_sweep_axis(s, "--set"));
    std::vector<std::size_t> counts;
    for (const io::SweepAxis& axis : axes) counts.push_back(axis.values.size());
    if (options.map) {
        check_limit("--set", counts, kMaxSweepSolves, "variants");
    } else {
        counts.push_back(options.trims.size());
        check_limit("--set x --trim", counts, kMaxSweepSolves, "trims");
        io::check_output_path(options.output);
    }
    require_tyre_yaml_files(options.vehicle, "sweep");
    const io::VehicleVariants variants = load_variants(options.vehicle);
    // Every value once on its own first, so that a bad one fails before any solve.
    for (const io::SweepAxis& axis : axes) {
        for (const double value : axis.values) variants.with(std::vector{io::Assignment{axis.parameter, value}});
    }
    const std::vector<Variant> factorial = io::full_factorial(axes);
    if (options.map) {
        write_maps(options, variants, factorial);
    } else {
        write_trims(options, variants, factorial);
    }
}

}  // namespace

void register_sweep_command(CLI::App& app) {
    auto options = std::make_shared<SweepOptions>();
    CLI::App* cmd = app.add_subcommand("sweep", "Trim (or map) every variant of a full factorial of parameters");
    add_vehicle_options(*cmd, options->vehicle);
    cmd->add_option("--set", options->sets,
                    "PARAMETER=VALUES, e.g. front.LKYC=0.9,1.0,1.1 or bike.geometry.trail_m=0.09:0.12:0.01 "
                    "(repeat for a full factorial; docs/sweep.md)");
    cmd->add_option("--trim", options->trims, "a target SPEED@RADIUS, SPEED@ROLL or RADIUS@ROLL, e.g. 40km/h@30m (repeat)");
    cmd->add_option("--format", options->format, "csv | table")->capture_default_str();
    cmd->add_option("-o,--output", options->output,
                    "the file (default: standard output); with --map a directory, or a pattern with {}");
    cmd->add_flag("--map", options->map, "write one handling map per variant instead of trims");
    cmd->add_flag("--stability", options->stability,
                  "with --trim: add each trim's weave, wobble and capsize columns (MODEL.md §12)");
    cmd->add_option("--control", options->control, "with --stability: free | fixed")->capture_default_str();
    cmd->add_option("--roll", options->roll, "with --map: roll angles in degrees, start:end:step");
    cmd->add_option("--steer", options->steer, "with --map: steer angles in degrees, start:end:step");
    add_precision_option(*cmd, options->digits, "15");
    cmd->callback([options] { run_sweep_command(*options); });
}

}  // namespace steadyturn::cli
