#pragma once
// Rows of text cells as aligned columns, for people (`--format table` of
// sweep and compare): a header, then the rows, each column as wide as its
// widest cell, columns two spaces apart, empty cells shown as "-".

#include <ostream>
#include <string>
#include <vector>

namespace steadyturn::io {

struct TextTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;  // each as long as the header
};

void write_text_table(std::ostream& out, const TextTable& table);

// A number rounded for reading, 6 significant digits ("25.8198", "1.90161");
// "" for a non-finite value.
std::string readable_number(double value);

// As readable_number, for a cell printed in full by another writer ("" stays "").
std::string readable_cell(const std::string& full);

}  // namespace steadyturn::io
