#pragma once
// A point in the three formats of `steadyturn point`: an aligned table for
// people (speed also in km/h), JSON and CSV carrying every column of
// io/point_columns.hpp.

#include <ostream>
#include <string_view>

#include "solver/point_result.hpp"

namespace steadyturn::io {

enum class PointFormat { table, json, csv };

PointFormat parse_point_format(std::string_view text);  // throws InputError

void write_point(std::ostream& out, const solver::PointResult& p, PointFormat format);

// The CSV header line and one row per point (shared with `map`).
void write_point_csv_header(std::ostream& out);
void write_point_csv_row(std::ostream& out, const solver::PointResult& p);

}  // namespace steadyturn::io
