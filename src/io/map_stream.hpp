#pragma once
// A map solved and written as a stream (docs/map.md "Streaming"), for `map`
// and each map of `sweep --map`: the head first, then each roll's lines as
// the worker that solved the roll formats them, handed to the stream in grid
// order (solver::stream_map), then the `# tir_ranges` line of a .tir tyre.
// Memory is a few rows per thread whatever the grid's size; the bytes are
// those of io::write_map_csv of the whole map, for any thread count.

#include <optional>
#include <ostream>

#include "dynamics/state.hpp"
#include "io/map_csv.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/map_solver.hpp"

namespace steadyturn::io {

struct MapStreamOptions {
    MapProvenance provenance;
    int digits = kDefaultSignificantDigits;  // --precision
    // `map --stability`: each solved point's modes (MODEL.md §12) appended.
    std::optional<dynamics::Control> stability;
};

// Writes the map CSV of `grid` to `out`. Throws the first error in grid
// order (e.g. a .tir tyre in `validity: error` mode outside its ranges):
// what was written before it stays in `out`, so callers write to a
// temporary file (io::write_output) to keep the all-or-nothing rule.
void write_map_stream(std::ostream& out, const LoadedVehicle& loaded, const solver::MapGrid& grid,
                      const solver::MapOptions& options, const MapStreamOptions& stream);

}  // namespace steadyturn::io
