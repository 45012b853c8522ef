#pragma once
// The options `compare` and `fit` share: the log file and how to read it
// (io/log_reader.hpp), and the thresholds of the segment search
// (solver/segments.hpp), in the units people use (deg, km/h, s).

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "io/log_reader.hpp"
#include "solver/compare.hpp"
#include "solver/segments.hpp"

namespace steadyturn::cli {

struct LogCommandOptions {
    std::string log;
    std::string format = "auto";
    std::string columns;
    std::string units;
    // solver::SegmentCriteria in friendly units, defaults as there.
    double min_roll_deg = 5.0;
    double roll_spread_deg = 1.5;
    double steer_spread_deg = 0.5;
    double speed_spread_kmh = 2.0;
    double min_duration_s = 1.0;
};

void add_log_options(CLI::App& cmd, LogCommandOptions& options);

// The segments of the log, measured (means and spreads). Throws InputError
// for a bad log or bad thresholds.
std::vector<solver::SegmentMeasurement> read_segments(const LogCommandOptions& options);

}  // namespace steadyturn::cli
