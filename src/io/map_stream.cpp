#include "io/map_stream.hpp"

#include <mutex>
#include <string>
#include <vector>

#include "io/stability_format.hpp"
#include "io/tir_range_report.hpp"
#include "solver/stability.hpp"

namespace steadyturn::io {

void write_map_stream(std::ostream& out, const LoadedVehicle& loaded, const solver::MapGrid& grid,
                      const solver::MapOptions& options, const MapStreamOptions& stream) {
    const vehicle::Vehicle& v = loaded.vehicle;
    MapCsvLayout layout{{}, grid.axis == solver::MapAxis::speed ? grid.speed_mps : std::span<const double>{},
                        stream.digits};
    if (stream.stability) layout.trailing_names = stability_summary_columns();
    write_map_csv_head(out, stream.provenance, layout);

    // A .tir tyre: how many points needed it outside its ranges, counted
    // row by row in the workers, written after the rows (docs/tir.md).
    TirRangeUse ranges;
    std::mutex ranges_mutex;
    const auto format = [&](std::size_t, const std::vector<solver::PointResult>& points, std::string& text) {
        for (const solver::PointResult& p : points) check_tir_ranges(loaded, p);
        const TirRangeUse row_ranges = count_tir_range_use(v, points);
        {
            const std::lock_guard lock(ranges_mutex);
            ranges += row_ranges;
        }
        std::vector<std::vector<std::string>> cells;
        if (stream.stability) {
            // This worker's thread only: the rows are the parallel work.
            const std::vector<dynamics::Spectrum> spectra = solver::map_spectra(v, points, *stream.stability, 1);
            cells.reserve(spectra.size());
            for (const dynamics::Spectrum& s : spectra) cells.push_back(stability_summary_cells(s));
        }
        append_map_csv_rows(text, layout, points, cells);
    };
    const auto write = [&](std::size_t, std::string_view text) {
        out.write(text.data(), static_cast<std::streamsize>(text.size()));
    };
    solver::stream_map(v, grid, options, format, write);
    const std::string line = tir_range_line(ranges);
    if (!line.empty()) out << line << '\n';
}

}  // namespace steadyturn::io
