#include "cli/log_options.hpp"

#include "io/input_error.hpp"
#include "io/number_rule.hpp"
#include "io/number_text.hpp"
#include "io/units.hpp"

namespace steadyturn::cli {
namespace {

double checked(double value, const char* option, const io::Rule& rule) {
    if (!rule.accepts(value)) throw io::InputError(std::string(option) + ": " + rule.violation(io::format_number(value)));
    return value;
}

}  // namespace

void add_log_options(CLI::App& cmd, LogCommandOptions& o) {
    cmd.add_option("--log", o.log, "the logged run, a CSV file (generic or AiM Race Studio export)")->required();
    cmd.add_option("--format", o.format, "format of the log: auto | aim | generic")->capture_default_str();
    cmd.add_option("--columns", o.columns,
                   "log columns of the channels, e.g. time=Time,speed=GPS_Speed,roll=Roll,steer=Steer "
                   "(also radius, yaw_rate, lat_acc; docs/compare.md)");
    cmd.add_option("--units", o.units, "units of the channels, e.g. speed=km/h,roll=deg,steer=deg");
    cmd.add_option("--min-roll", o.min_roll_deg, "segments: smallest |roll| in degrees")->capture_default_str();
    cmd.add_option("--roll-spread", o.roll_spread_deg, "segments: largest roll spread (max - min) in degrees")
        ->capture_default_str();
    cmd.add_option("--steer-spread", o.steer_spread_deg, "segments: largest steer spread in degrees")
        ->capture_default_str();
    cmd.add_option("--speed-spread", o.speed_spread_kmh, "segments: largest speed spread in km/h")
        ->capture_default_str();
    cmd.add_option("--min-duration", o.min_duration_s, "segments: shortest duration in seconds")->capture_default_str();
}

std::vector<solver::SegmentMeasurement> read_segments(const LogCommandOptions& o) {
    const io::LogOptions log_options = io::parse_log_options(o.format, o.columns, o.units);
    solver::SegmentCriteria criteria;
    // Trim needs a roll (speed + roll); upright there is no turn to trim.
    criteria.min_abs_roll_rad = io::deg_to_rad(checked(o.min_roll_deg, "--min-roll", io::Rule::positive));
    criteria.max_roll_spread_rad = io::deg_to_rad(checked(o.roll_spread_deg, "--roll-spread", io::Rule::non_negative));
    criteria.max_steer_spread_rad =
        io::deg_to_rad(checked(o.steer_spread_deg, "--steer-spread", io::Rule::non_negative));
    criteria.max_speed_spread_mps = checked(o.speed_spread_kmh, "--speed-spread", io::Rule::non_negative) / io::kKmhPerMps;
    criteria.min_duration_s = checked(o.min_duration_s, "--min-duration", io::Rule::non_negative);
    const io::LogRead log = io::read_log(o.log, log_options);
    return solver::measure_segments(log.samples, solver::find_segments(log.samples, criteria));
}

}  // namespace steadyturn::cli
