#pragma once
// The CSV of `steadyturn map` (docs/map.md): `#` comment lines that say where
// the map came from, then exactly the columns of `steadyturn point --format
// csv` (io/point_columns.hpp), one row per grid point in grid order (roll
// major, steer minor, as solver::MapGrid::index).
//
//   # steadyturn 0.1.0 map
//   # command: steadyturn map --bike params/x.yaml --roll 5:40:0.5 --steer 1:6:0.05 --method newton
//   # bike: params/x.yaml fnv1a64 0123456789abcdef
//   # rear_tyre: ...
//   # front_tyre: ...
//   # front_tyre_tir: ...           # the .tir a tyre YAML of model: tir names
//   status,reason,roll_deg,...
//
// A roll × speed map has one more column first, `target_speed_kmh`, the
// grid's speed (kept for points without a turn, whose steer is empty).
//
// Nothing in it depends on how the map was computed (threads, output path),
// so the same inputs give the same bytes.

#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "io/number_text.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/point_result.hpp"

namespace steadyturn::io {

struct InputFile {
    std::string role;  // "bike", "rear_tyre", "front_tyre"
    std::string path;
    std::string fnv1a64_hex;  // io/file_hash.hpp, taken when the inputs were read
};

struct MapProvenance {
    std::string command;  // the options that decide the content
    std::vector<InputFile> inputs;
};

// The bike and tyre files a loaded vehicle was read from, hashed now.
std::vector<InputFile> vehicle_input_files(const LoadedVehicle& loaded);

// What a map CSV's lines hold beyond the point's own columns, and how its
// numbers are written.
struct MapCsvLayout {
    // Columns appended after the point's own (e.g. `map --stability`'s modes).
    std::span<const std::string_view> trailing_names;
    // Roll × speed maps: the grid speeds of one roll, written as the leading
    // column `target_speed_kmh`; empty for a roll × steer map.
    std::span<const double> target_speeds_mps;
    // Significant digits of the point's numbers (--precision); trailing
    // cells are written as given.
    int digits = kDefaultSignificantDigits;
};

// The comment lines and the header line.
void write_map_csv_head(std::ostream& out, const MapProvenance& provenance, const MapCsvLayout& layout);

// One line per point appended to `out`. `points` start at the first point
// of a roll (the target speed of point k is target_speeds_mps[k % size]);
// `trailing_cells[k]` are point k's trailing cells (empty: all empty), and
// an empty span gives every point empty trailing cells.
void append_map_csv_rows(std::string& out, const MapCsvLayout& layout, std::span<const solver::PointResult> points,
                         std::span<const std::vector<std::string>> trailing_cells = {});

// Columns appended after the point's own, for write_map_csv: their names,
// and per point its cells (empty: none for that point).
struct TrailingColumns {
    std::span<const std::string_view> names;
    std::vector<std::vector<std::string>> cells;  // one per point, or empty for none at all
};

// A whole map held in memory: the head, then every point's line, as
// MapCsvLayout says (`target_speeds_mps`, `digits`).
void write_map_csv(std::ostream& out, const MapProvenance& provenance, std::span<const solver::PointResult> points,
                   const TrailingColumns& trailing = {}, std::span<const double> target_speeds_mps = {},
                   int digits = kDefaultSignificantDigits);

}  // namespace steadyturn::io
