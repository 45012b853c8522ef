#include "io/map_csv.hpp"

#include <sstream>
#include <tuple>

#include "io/file_hash.hpp"
#include "io/number_text.hpp"
#include "io/point_format.hpp"
#include "io/units.hpp"

namespace steadyturn::io {

std::vector<InputFile> vehicle_input_files(const LoadedVehicle& loaded) {
    std::vector<InputFile> files{{"bike", loaded.file, file_fnv1a64_hex(loaded.file)},
                                 {"rear_tyre", loaded.rear_tyre_file, file_fnv1a64_hex(loaded.rear_tyre_file)},
                                 {"front_tyre", loaded.front_tyre_file, file_fnv1a64_hex(loaded.front_tyre_file)}};
    // A tyre YAML of model: tir names a .tir, which decides the map as much.
    for (const auto& [role, tyre, file] : {std::tuple{"rear_tyre_tir", &loaded.vehicle.rear_wheel.tyre,
                                                      &loaded.rear_tyre_file},
                                           std::tuple{"front_tyre_tir", &loaded.vehicle.front_wheel.tyre,
                                                      &loaded.front_tyre_file}}) {
        if (tyre->kind == tyre::TyreModelKind::tir && tyre->mf6.file != *file) {
            files.push_back({role, tyre->mf6.file, file_fnv1a64_hex(tyre->mf6.file)});
        }
    }
    return files;
}

namespace {

// Rows are written in blocks of about this many bytes: one ostream call per
// block instead of dozens per row.
constexpr std::size_t kBlockBytes = 1 << 16;

// One point's line: the leading target speed of a roll × speed map, the
// point's columns, `names.size()` trailing cells (`cells`, or all empty).
class MapLineWriter {
public:
    explicit MapLineWriter(const MapCsvLayout& layout) : layout_(layout) {
        if (!layout.target_speeds_mps.empty()) leading_.push_back({"target_speed_kmh", "", false});
    }

    // `k`: the point's place in its roll.
    void append(std::string& out, const solver::PointResult& p, std::size_t k, const std::vector<std::string>* cells) {
        if (!leading_.empty()) {
            // Roll × speed maps lead with the grid's speed, in the digits of
            // every number of the map (docs/model-choices.md).
            std::string& text = leading_.front().text;
            text.clear();
            const std::span<const double> speeds = layout_.target_speeds_mps;
            append_significant(text, kKmhPerMps * speeds[k % speeds.size()], layout_.digits);
        }
        append_point_csv_row(out, p, leading_, layout_.digits);
        if (layout_.trailing_names.empty()) return;
        out.pop_back();  // the point's newline, after which the trailing cells go
        for (std::size_t c = 0; c < layout_.trailing_names.size(); ++c) {
            out += ',';
            if (cells != nullptr && !cells->empty()) out += (*cells)[c];
        }
        out += '\n';
    }

    std::span<const LeadingCell> leading() const { return leading_; }

private:
    const MapCsvLayout& layout_;
    std::vector<LeadingCell> leading_;
};

}  // namespace

void write_map_csv_head(std::ostream& out, const MapProvenance& provenance, const MapCsvLayout& layout) {
    out << "# steadyturn " << STEADYTURN_VERSION << " map\n";
    out << "# command: " << provenance.command << '\n';
    for (const InputFile& f : provenance.inputs) {
        out << "# " << f.role << ": " << f.path << " fnv1a64 " << f.fnv1a64_hex << '\n';
    }
    std::ostringstream header;
    write_point_csv_header(header, MapLineWriter(layout).leading());
    std::string line = header.str();
    line.pop_back();
    for (const std::string_view name : layout.trailing_names) {
        line += ',';
        line += name;
    }
    out << line << '\n';
}

void append_map_csv_rows(std::string& out, const MapCsvLayout& layout, std::span<const solver::PointResult> points,
                         std::span<const std::vector<std::string>> trailing_cells) {
    MapLineWriter line(layout);
    for (std::size_t k = 0; k < points.size(); ++k) {
        line.append(out, points[k], k, trailing_cells.empty() ? nullptr : &trailing_cells[k]);
    }
}

void write_map_csv(std::ostream& out, const MapProvenance& provenance, std::span<const solver::PointResult> points,
                   const TrailingColumns& trailing, std::span<const double> target_speeds_mps, int digits) {
    const MapCsvLayout layout{trailing.names, target_speeds_mps, digits};
    write_map_csv_head(out, provenance, layout);
    MapLineWriter line(layout);
    std::string block;
    block.reserve(2 * kBlockBytes);
    for (std::size_t i = 0; i < points.size(); ++i) {
        line.append(block, points[i], i, trailing.cells.empty() ? nullptr : &trailing.cells[i]);
        if (block.size() < kBlockBytes) continue;
        out.write(block.data(), static_cast<std::streamsize>(block.size()));
        block.clear();
    }
    out.write(block.data(), static_cast<std::streamsize>(block.size()));
}

}  // namespace steadyturn::io
