// `steadyturn map`: the handling map of seed 001 Figures 12, 15–18 — every
// steady turn of a roll × steer grid (or, with --speed, of a roll × speed
// grid, seed 004 Figures 20–24), each roll's principal arc traced once, on all cores
// (solver/map_solver.hpp), streamed row by row into one CSV
// (io/map_stream.hpp, io/map_csv.hpp, docs/map.md).

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/precision_option.hpp"
#include "cli/limits.hpp"
#include "cli/progress_bar.hpp"
#include "cli/vehicle_options.hpp"
#include "dynamics/state_derivative.hpp"
#include "io/angle_limits.hpp"
#include "io/grid_spec.hpp"
#include "io/input_error.hpp"
#include "io/map_stream.hpp"
#include "io/number_text.hpp"
#include "io/output_file.hpp"
#include "io/stability_format.hpp"
#include "io/units.hpp"
#include "solver/map_solver.hpp"

namespace steadyturn::cli {
namespace {

// The seed's charts span roll 5–40° and steer 1–6° (seed 001 Figures 12,
// 16–18). Steps of 0.5° and 0.05° give 71 × 101 points, fine enough for
// smooth contours and iso-lines yet a fraction of a second to solve.
constexpr const char* kDefaultRoll_deg = "5:40:0.5";
constexpr const char* kDefaultSteer_deg = "1:6:0.05";

struct MapCommandOptions {
    VehicleOptions vehicle;
    std::string roll = kDefaultRoll_deg;
    std::string steer = kDefaultSteer_deg;
    std::string speed;  // given: a roll × speed map instead of roll × steer
    std::string method = "newton";
    std::string output;
    int threads = 0;  // 0: one per core
    int digits = io::kDefaultSignificantDigits;
    bool stability = false;       // append the modes of each solved point (MODEL.md §12)
    std::string control = "free";
};

solver::SolveMethod parse_method(const std::string& text) {
    if (text == "newton") return solver::SolveMethod::newton;
    if (text == "fixed-point") return solver::SolveMethod::fixed_point;
    throw io::InputError("--method: expected newton or fixed-point, got '" + text + "'");
}

std::vector<double> map_axis_rad(const std::string& text, const char* option) {
    std::vector<double> values = io::parse_range(text, option, io::kAngleRule_deg);
    for (double& value : values) value = io::deg_to_rad(value);
    return values;
}

// min(requested, rows, kMaxThreads): a row is the unit of work, so more
// threads than rows would idle. Says so on stderr when an explicit --threads
// is cut (the default, one per core, is cut to the rows silently).
unsigned worker_threads(const solver::MapOptions& options, std::size_t rows) {
    const unsigned wanted = solver::map_threads(options);
    const auto used = static_cast<unsigned>(std::min<std::size_t>({wanted, rows, kMaxThreads}));
    if (used < wanted && options.threads > 0) {
        std::cerr << "steadyturn: note: --threads " << options.threads << ": using " << used
                  << " (at most one per --roll value, " << rows << " here, and at most " << kMaxThreads << ")\n";
    }
    return std::max(used, 1u);
}

// An argument as the shell would need it: bare when it is plainly safe,
// else in single quotes.
std::string shell_word(const std::string& text) {
    const bool plain = !text.empty() && text.find_first_not_of(
                                            "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz"
                                            "0123456789_./:,+-=") == std::string::npos;
    if (plain) return text;
    std::string quoted = "'";
    for (const char ch : text) quoted += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    return quoted + "'";
}

// The options that decide the map's content, as a command that remakes it.
// Threads and the output path are left out: they change nothing in the
// file, and the file must be the same bytes for any of them.
std::string content_command(const MapCommandOptions& o) {
    std::string command = "steadyturn map --bike " + shell_word(o.vehicle.bike);
    if (!o.vehicle.front.empty()) command += " --front " + shell_word(o.vehicle.front);
    if (!o.vehicle.rear.empty()) command += " --rear " + shell_word(o.vehicle.rear);
    command += vehicle_command_words(o.vehicle);
    command += " --roll " + shell_word(o.roll);
    command += o.speed.empty() ? " --steer " + shell_word(o.steer) : " --speed " + shell_word(o.speed);
    command += " --method " + shell_word(o.method);
    if (o.stability) command += " --stability --control " + shell_word(o.control);
    return command;
}

void run_map_command(const MapCommandOptions& options) {
    solver::MapOptions map_options;
    map_options.point.method = parse_method(options.method);
    if (options.threads < 0) {
        throw io::InputError("--threads: expected a number of threads >= 1 (0: one per core), got " +
                             std::to_string(options.threads));
    }
    map_options.threads = static_cast<unsigned>(options.threads);
    solver::MapGrid grid;
    grid.roll_rad = map_axis_rad(options.roll, "--roll");
    if (options.speed.empty()) {
        grid.steer_rad = map_axis_rad(options.steer, "--steer");
    } else {
        grid.axis = solver::MapAxis::speed;
        grid.speed_mps = io::parse_quantity_grid(options.speed, "--speed", io::Dimension::speed);
    }
    check_map_limits(grid.roll_rad.size(), grid.columns(), options.speed.empty() ? "--steer" : "--speed");
    map_options.threads = worker_threads(map_options, grid.roll_rad.size());
    const dynamics::Control control = io::parse_control(options.control);
    io::check_output_path(options.output);
    const io::LoadedVehicle loaded = load_vehicle(options.vehicle);
    // A tyre without relaxation coefficients has no dynamics: refuse before solving.
    if (options.stability) (void)dynamics::make_model(loaded.vehicle, control, 0.0, 0.0);
    io::MapStreamOptions stream{{content_command(options), io::vehicle_input_files(loaded)}, options.digits, {}};
    if (options.stability) stream.stability = control;

    ProgressBar progress("map");
    map_options.on_row_done = [&progress](std::size_t done, std::size_t total) { progress.update(done, total); };
    // Streamed: each row is written as soon as the rows before it are, into
    // a temporary file renamed over the target only when the map is whole
    // (io/output_file.hpp), so an error or Ctrl-C leaves no half map.
    io::write_output(options.output, [&](std::ostream& out) {
        io::write_map_stream(out, loaded, grid, map_options, stream);
    });
}

}  // namespace

void register_map_command(CLI::App& app) {
    auto options = std::make_shared<MapCommandOptions>();
    CLI::App* cmd = app.add_subcommand("map", "Solve the steady turns of a roll x steer grid (a handling map)");
    add_vehicle_options(*cmd, options->vehicle);
    cmd->add_option("--roll", options->roll, "roll angles in degrees, start:end:step")->capture_default_str();
    CLI::Option* steer =
        cmd->add_option("--steer", options->steer, "steer angles in degrees, start:end:step")->capture_default_str();
    cmd->add_option("--speed", options->speed,
                    "instead of --steer, a roll x speed map: speeds with their unit, e.g. 20:250:5km/h")
        ->excludes(steer);
    cmd->add_option("--method", options->method, "newton | fixed-point (the seed's alternation)")
        ->capture_default_str();
    cmd->add_option("--threads", options->threads, "worker threads (default 0: one per core)")->capture_default_str();
    cmd->add_flag("--stability", options->stability,
                  "append each solved point's modes: weave, wobble, capsize, largest real part, stable (MODEL.md §12)");
    cmd->add_option("--control", options->control, "with --stability: free (steer torque held) | fixed (steer locked)")
        ->capture_default_str();
    cmd->add_option("-o,--output", options->output, "write the CSV to this file (default: standard output)");
    add_precision_option(*cmd, options->digits, "15");
    cmd->callback([options] { run_map_command(*options); });
}

}  // namespace steadyturn::cli
