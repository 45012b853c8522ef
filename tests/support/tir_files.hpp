#pragma once
// The redistributable .tir files of ../shared/tir (MFeval, ExternData;
// licences beside them), and tyre YAMLs that wrap them, written for a test.

#include <string>

#include "support/files.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn::test {

inline std::string shared_tir(const std::string& name) {
    return source_path("../shared/tir/" + name);
}

inline const char* const kBookTir = "PacejkaBook_Defaults.tir";            // FITTYP 61, symmetric
inline const char* const kMF62Tir = "MagicFormula62_Parameters.tir";      // FITTYP 62, shifts not zero
inline const char* const kExternDataTir = "ExternData_sample_MF61.tir";   // FITTYP 61, 'Newton'

// A tyre YAML of model: tir wrapping the shared file `tir`, with the crown
// radius given and `extra` appended (e.g. a tir: section); returns its path.
inline std::string write_tir_wrapper(const TempDir& dir, const std::string& name, const std::string& tir,
                                     double crown_radius_m, const std::string& extra = "") {
    return dir.write(name, "name: " + tir + " as a motorcycle tyre\n"
                           "source: ../shared/tir/" + tir + " (test wrapper)\n"
                           "model: tir\n"
                           "file: " + shared_tir(tir) + "\n"
                           "geometry:\n"
                           "  crown_radius_m: " + std::to_string(crown_radius_m) + "\n" + extra);
}

}  // namespace steadyturn::test
