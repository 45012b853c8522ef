// `steadyturn tyre`: tabulate one tyre's forces and moment over a grid of
// load, camber, slip angle and longitudinal slip (MODEL.md §7), as CSV.

#include <memory>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "io/csv_writer.hpp"
#include "io/grid_spec.hpp"
#include "io/input_error.hpp"
#include "io/output_file.hpp"
#include "io/tyre_loader.hpp"
#include "io/units.hpp"
#include "tyre/tyre_model.hpp"

namespace steadyturn::cli {

namespace {

struct TyreOptions {
    std::string file;
    std::string load;
    std::string camber;
    std::string slip;
    std::string kappa = "0";
    std::string output;
};

void run_tyre_command(const TyreOptions& options) {
    const tyre::Tyre tyre = io::load_tyre_file(options.file);
    if (tyre.kind == tyre::TyreModelKind::rigid) {
        throw io::InputError(options.file + ": tyre '" + tyre.name +
                             "' is rigid: it has no force law to tabulate (MODEL.md §7)");
    }
    // The Magic Formula is meaningless at N <= 0 (MODEL.md §7).
    const std::vector<double> loads = io::parse_grid_values(options.load, "--load", io::Rule::positive);
    const std::vector<double> cambers_deg = io::parse_grid_values(options.camber, "--camber");
    const std::vector<double> slips_deg = io::parse_grid_values(options.slip, "--slip");
    const std::vector<double> kappas = io::parse_grid_values(options.kappa, "--kappa");

    io::write_output(options.output, [&](std::ostream& out) {
        io::write_csv_header(out, {"load_N", "camber_deg", "slip_deg", "kappa", "Fx_N", "Fy_N", "Mz_Nm", "Fy_over_Fz"});
        for (const double load : loads) {
            for (const double camber_deg : cambers_deg) {
                for (const double slip_deg : slips_deg) {
                    for (const double kappa : kappas) {
                        const tyre::TyreForces<double> f = tyre::tyre_forces(
                            tyre, io::deg_to_rad(slip_deg), io::deg_to_rad(camber_deg), load, kappa);
                        io::write_csv_row(out, {load, camber_deg, slip_deg, kappa, f.Fx_N, f.Fy_N, f.Mz_Nm,
                                                f.Fy_N / load});
                    }
                }
            }
        }
    });
}

}  // namespace

void register_tyre_command(CLI::App& app) {
    auto options = std::make_shared<TyreOptions>();
    CLI::App* cmd = app.add_subcommand(
        "tyre", "Tabulate a tyre's Fx, Fy, Mz over load, camber, slip angle and longitudinal slip (CSV)");
    const std::string grid = "a value, a list x1,x2,... or a range start:end:step";
    cmd->add_option("file", options->file, "tyre file, e.g. tyres/sharp2004-120-70-front.yaml")->required();
    cmd->add_option("--load", options->load, "load in N: " + grid)->required();
    cmd->add_option("--camber", options->camber, "camber in degrees: " + grid)->required();
    cmd->add_option("--slip", options->slip, "slip angle in degrees: " + grid)->required();
    cmd->add_option("--kappa", options->kappa, "longitudinal slip: " + grid)->capture_default_str();
    cmd->add_option("-o,--output", options->output, "write the CSV to this file (default: standard output)");
    cmd->callback([options] { run_tyre_command(*options); });
}

}  // namespace steadyturn::cli
