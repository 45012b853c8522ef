#pragma once
// The tyre files shipped in tyres/, loaded for tests.

#include <array>
#include <string>

#include "io/tyre_loader.hpp"
#include "support/files.hpp"

namespace steadyturn::test {

inline const char* const kFrontTyreFile = "tyres/sharp2004-120-70-front.yaml";
inline const char* const kRearTyreFile = "tyres/sharp2004-180-55-rear.yaml";
inline const char* const kTyre16070File = "tyres/sharp2004-160-70.yaml";

// A Magic Formula tyre and three loads: below, at and above its Fz0.
struct ShippedTyreCase {
    const char* name;  // test-name suffix
    const char* file;
    std::array<double, 3> loads_N;
};

inline const ShippedTyreCase kShippedMagicFormulaTyres[] = {
    {"Front120_70", kFrontTyreFile, {500.0, 1100.0, 2000.0}},
    {"Rear180_55", kRearTyreFile, {800.0, 1600.0, 3000.0}},
    {"Tyre160_70", kTyre16070File, {800.0, 1600.0, 3000.0}},
};

inline std::string shipped_case_name(const ShippedTyreCase& c) { return c.name; }

inline tyre::Tyre load_shipped_tyre(const std::string& relative) {
    return io::load_tyre_file(source_path(relative));
}

}  // namespace steadyturn::test
