#pragma once
// Logged runs from CSV files (docs/compare.md): a generic CSV (a header row
// of column names, then one row of numbers per sample) or the CSV export of
// AiM Race Studio, the logger of seed 001:
//
//   "Format","AiM CSV File"          ← detected by this first line
//   "Session","..."                  ← metadata rows, up to a blank line
//   ...
//                                    ← blank line
//   "Time","GPS Speed","Roll",...    ← header: channel names
//   "s","km/h","deg",...             ← units row
//   "0.000","42.1","34.2",...        ← data (quoted or not; blank lines skipped)
//
// Channels (key: meaning, unit by default, generic column, AiM column):
//   time:     time                     s      time      Time        required
//   speed:    speed (rear contact)     km/h   speed     GPS Speed   required
//   roll:     roll, right positive     deg    roll      Roll        required
//   steer:    steer, right positive    deg    steer     Steer       required
//   radius:   turn radius              m      radius    GPS Radius  optional
//   yaw_rate: yaw rate                 deg/s  yaw_rate  GPS Gyro    optional
//   lat_acc:  lateral acceleration     g      lat_acc   GPS LatAcc  optional
// Column names match exactly, else ignoring case. An optional channel is read
// when its column is there (or named in --columns, which then requires it).
// The unit of a channel is the one given in --units, else the AiM units
// row's (when it is a unit of that kind), else the default.
//
// Every problem is one InputError line naming the file, the 1-based line and,
// where there is one, the column: "run.csv:12: column 'Roll' (3): expected a
// number, got 'abc'".

#include <map>
#include <string>
#include <string_view>

#include "solver/log_samples.hpp"

namespace steadyturn::io {

enum class LogFormat { automatic, aim, generic };

struct LogOptions {
    LogFormat format = LogFormat::automatic;
    std::map<std::string, std::string> columns;  // channel key → column name
    std::map<std::string, std::string> units;    // channel key → unit name
};

// From the texts of --format (aim | generic | auto), --columns
// (key=NAME,...) and --units (key=UNIT,...). Throws InputError.
LogOptions parse_log_options(std::string_view format, std::string_view columns, std::string_view units);

struct LogRead {
    solver::LogSamples samples;
    LogFormat format = LogFormat::generic;  // as detected
};

LogRead read_log(const std::string& path, const LogOptions& options);

}  // namespace steadyturn::io
