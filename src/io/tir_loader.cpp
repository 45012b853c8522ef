#include "io/tir_loader.hpp"
#include "io/plain_text.hpp"

#include <array>
#include <cctype>
#include <filesystem>
#include <numbers>
#include <optional>

#include "io/input_error.hpp"
#include "io/number_text.hpp"
#include "io/tir_file.hpp"

namespace steadyturn::io {

namespace {

template <class Group>
struct TirField {
    std::string_view key;
    double Group::*member;
};

constexpr std::string_view kNeeded = "needed by the MF 6.1/6.2 equations";

constexpr MF6ScalingField kScaling[] = {
    {"LFZO", &tyre::MF6Scaling::LFZO},
    {"LCX", &tyre::MF6Scaling::LCX},
    {"LMUX", &tyre::MF6Scaling::LMUX},
    {"LEX", &tyre::MF6Scaling::LEX},
    {"LKX", &tyre::MF6Scaling::LKX},
    {"LHX", &tyre::MF6Scaling::LHX},
    {"LVX", &tyre::MF6Scaling::LVX},
    {"LCY", &tyre::MF6Scaling::LCY},
    {"LMUY", &tyre::MF6Scaling::LMUY},
    {"LEY", &tyre::MF6Scaling::LEY},
    {"LKY", &tyre::MF6Scaling::LKY},
    {"LHY", &tyre::MF6Scaling::LHY},
    {"LVY", &tyre::MF6Scaling::LVY},
    {"LTR", &tyre::MF6Scaling::LTR},
    {"LRES", &tyre::MF6Scaling::LRES},
    {"LXAL", &tyre::MF6Scaling::LXAL},
    {"LYKA", &tyre::MF6Scaling::LYKA},
    {"LVYKA", &tyre::MF6Scaling::LVYKA},
    {"LS", &tyre::MF6Scaling::LS},
    {"LKYC", &tyre::MF6Scaling::LKYC},
    {"LKZC", &tyre::MF6Scaling::LKZC},
    {"LVMX", &tyre::MF6Scaling::LVMX},
    {"LMX", &tyre::MF6Scaling::LMX},
    {"LMY", &tyre::MF6Scaling::LMY}
};
constexpr TirField<tyre::MF6Longitudinal> kLongitudinal[] = {
    {"PCX1", &tyre::MF6Longitudinal::PCX1},
    {"PDX1", &tyre::MF6Longitudinal::PDX1},
    {"PDX2", &tyre::MF6Longitudinal::PDX2},
    {"PDX3", &tyre::MF6Longitudinal::PDX3},
    {"PEX1", &tyre::MF6Longitudinal::PEX1},
    {"PEX2", &tyre::MF6Longitudinal::PEX2},
    {"PEX3", &tyre::MF6Longitudinal::PEX3},
    {"PEX4", &tyre::MF6Longitudinal::PEX4},
    {"PKX1", &tyre::MF6Longitudinal::PKX1},
    {"PKX2", &tyre::MF6Longitudinal::PKX2},
    {"PKX3", &tyre::MF6Longitudinal::PKX3},
    {"PHX1", &tyre::MF6Longitudinal::PHX1},
    {"PHX2", &tyre::MF6Longitudinal::PHX2},
    {"PVX1", &tyre::MF6Longitudinal::PVX1},
    {"PVX2", &tyre::MF6Longitudinal::PVX2},
    {"PPX1", &tyre::MF6Longitudinal::PPX1},
    {"PPX2", &tyre::MF6Longitudinal::PPX2},
    {"PPX3", &tyre::MF6Longitudinal::PPX3},
    {"PPX4", &tyre::MF6Longitudinal::PPX4},
    {"RBX1", &tyre::MF6Longitudinal::RBX1},
    {"RBX2", &tyre::MF6Longitudinal::RBX2},
    {"RBX3", &tyre::MF6Longitudinal::RBX3},
    {"RCX1", &tyre::MF6Longitudinal::RCX1},
    {"REX1", &tyre::MF6Longitudinal::REX1},
    {"REX2", &tyre::MF6Longitudinal::REX2},
    {"RHX1", &tyre::MF6Longitudinal::RHX1}
};
constexpr TirField<tyre::MF6Lateral> kLateral[] = {
    {"PCY1", &tyre::MF6Lateral::PCY1},
    {"PDY1", &tyre::MF6Lateral::PDY1},
    {"PDY2", &tyre::MF6Lateral::PDY2},
    {"PDY3", &tyre::MF6Lateral::PDY3},
    {"PEY1", &tyre::MF6Lateral::PEY1},
    {"PEY2", &tyre::MF6Lateral::PEY2},
    {"PEY3", &tyre::MF6Lateral::PEY3},
    {"PEY4", &tyre::MF6Lateral::PEY4},
    {"PEY5", &tyre::MF6Lateral::PEY5},
    {"PKY1", &tyre::MF6Lateral::PKY1},
    {"PKY2", &tyre::MF6Lateral::PKY2},
    {"PKY3", &tyre::MF6Lateral::PKY3},
    {"PKY4", &tyre::MF6Lateral::PKY4},
    {"PKY5", &tyre::MF6Lateral::PKY5},
    {"PKY6", &tyre::MF6Lateral::PKY6},
    {"PKY7", &tyre::MF6Lateral::PKY7},
    {"PHY1", &tyre::MF6Lateral::PHY1},
    {"PHY2", &tyre::MF6Lateral::PHY2},
    {"PVY1", &tyre::MF6Lateral::PVY1},
    {"PVY2", &tyre::MF6Lateral::PVY2},
    {"PVY3", &tyre::MF6Lateral::PVY3},
    {"PVY4", &tyre::MF6Lateral::PVY4},
    {"PPY1", &tyre::MF6Lateral::PPY1},
    {"PPY2", &tyre::MF6Lateral::PPY2},
    {"PPY3", &tyre::MF6Lateral::PPY3},
    {"PPY4", &tyre::MF6Lateral::PPY4},
    {"PPY5", &tyre::MF6Lateral::PPY5},
    {"RBY1", &tyre::MF6Lateral::RBY1},
    {"RBY2", &tyre::MF6Lateral::RBY2},
    {"RBY3", &tyre::MF6Lateral::RBY3},
    {"RBY4", &tyre::MF6Lateral::RBY4},
    {"RCY1", &tyre::MF6Lateral::RCY1},
    {"REY1", &tyre::MF6Lateral::REY1},
    {"REY2", &tyre::MF6Lateral::REY2},
    {"RHY1", &tyre::MF6Lateral::RHY1},
    {"RHY2", &tyre::MF6Lateral::RHY2},
    {"RVY1", &tyre::MF6Lateral::RVY1},
    {"RVY2", &tyre::MF6Lateral::RVY2},
    {"RVY3", &tyre::MF6Lateral::RVY3},
    {"RVY4", &tyre::MF6Lateral::RVY4},
    {"RVY5", &tyre::MF6Lateral::RVY5},
    {"RVY6", &tyre::MF6Lateral::RVY6}
};
constexpr TirField<tyre::MF6Aligning> kAligning[] = {
    {"QBZ1", &tyre::MF6Aligning::QBZ1},
    {"QBZ2", &tyre::MF6Aligning::QBZ2},
    {"QBZ3", &tyre::MF6Aligning::QBZ3},
    {"QBZ4", &tyre::MF6Aligning::QBZ4},
    {"QBZ5", &tyre::MF6Aligning::QBZ5},
    {"QBZ9", &tyre::MF6Aligning::QBZ9},
    {"QBZ10", &tyre::MF6Aligning::QBZ10},
    {"QCZ1", &tyre::MF6Aligning::QCZ1},
    {"QDZ1", &tyre::MF6Aligning::QDZ1},
    {"QDZ2", &tyre::MF6Aligning::QDZ2},
    {"QDZ3", &tyre::MF6Aligning::QDZ3},
    {"QDZ4", &tyre::MF6Aligning::QDZ4},
    {"QDZ6", &tyre::MF6Aligning::QDZ6},
    {"QDZ7", &tyre::MF6Aligning::QDZ7},
    {"QDZ8", &tyre::MF6Aligning::QDZ8},
    {"QDZ9", &tyre::MF6Aligning::QDZ9},
    {"QDZ10", &tyre::MF6Aligning::QDZ10},
    {"QDZ11", &tyre::MF6Aligning::QDZ11},
    {"QEZ1", &tyre::MF6Aligning::QEZ1},
    {"QEZ2", &tyre::MF6Aligning::QEZ2},
    {"QEZ3", &tyre::MF6Aligning::QEZ3},
    {"QEZ4", &tyre::MF6Aligning::QEZ4},
    {"QEZ5", &tyre::MF6Aligning::QEZ5},
    {"QHZ1", &tyre::MF6Aligning::QHZ1},
    {"QHZ2", &tyre::MF6Aligning::QHZ2},
    {"QHZ3", &tyre::MF6Aligning::QHZ3},
    {"QHZ4", &tyre::MF6Aligning::QHZ4},
    {"PPZ1", &tyre::MF6Aligning::PPZ1},
    {"PPZ2", &tyre::MF6Aligning::PPZ2},
    {"SSZ1", &tyre::MF6Aligning::SSZ1},
    {"SSZ2", &tyre::MF6Aligning::SSZ2},
    {"SSZ3", &tyre::MF6Aligning::SSZ3},
    {"SSZ4", &tyre::MF6Aligning::SSZ4}
};
constexpr TirField<tyre::MF6Overturning> kOverturning[] = {
    {"QSX1", &tyre::MF6Overturning::QSX1},
    {"QSX2", &tyre::MF6Overturning::QSX2},
    {"QSX3", &tyre::MF6Overturning::QSX3},
    {"QSX4", &tyre::MF6Overturning::QSX4},
    {"QSX5", &tyre::MF6Overturning::QSX5},
    {"QSX6", &tyre::MF6Overturning::QSX6},
    {"QSX7", &tyre::MF6Overturning::QSX7},
    {"QSX8", &tyre::MF6Overturning::QSX8},
    {"QSX9", &tyre::MF6Overturning::QSX9},
    {"QSX10", &tyre::MF6Overturning::QSX10},
    {"QSX11", &tyre::MF6Overturning::QSX11},
    {"QSX12", &tyre::MF6Overturning::QSX12},
    {"QSX13", &tyre::MF6Overturning::QSX13},
    {"QSX14", &tyre::MF6Overturning::QSX14},
    {"PPMX1", &tyre::MF6Overturning::PPMX1}
};
constexpr TirField<tyre::MF6Rolling> kRolling[] = {
    {"QSY1", &tyre::MF6Rolling::QSY1},
    {"QSY2", &tyre::MF6Rolling::QSY2},
    {"QSY3", &tyre::MF6Rolling::QSY3},
    {"QSY4", &tyre::MF6Rolling::QSY4},
    {"QSY5", &tyre::MF6Rolling::QSY5},
    {"QSY6", &tyre::MF6Rolling::QSY6},
    {"QSY7", &tyre::MF6Rolling::QSY7},
    {"QSY8", &tyre::MF6Rolling::QSY8}
};

// Keys of MF-Tyre features other than the steady-state forces and moments
// that files carry in the coefficient sections: relaxation lengths (PTX*,
// PTY*), belt and gyroscopic terms (QTZ1, MBELT, LGYR, LSGKP, LSGAL), the
// parking moment (LMP), MF 5.2 camber scalings (LGAX, LGAY, LGAZ, PHY3), the
// book's QBZ6 (docs/tir.md) and the speed decay of friction LMUV (MFeval
// takes it as 0). Accepted and ignored.
constexpr std::string_view kIgnoredKeys[] = {"PTX1", "PTX2", "PTX3", "PTY1", "PTY2", "QTZ1", "MBELT",
                                             "LGYR", "LSGKP", "LSGAL", "LMP", "LGAX", "LGAY", "LGAZ",
                                             "PHY3", "QBZ6", "LMUV"};

// The sections whose every key the equations read; see the header.
struct CoefficientSection {
    std::string_view name;
    bool optional;  // [SCALING_COEFFICIENTS]: every factor defaults to 1
};
constexpr CoefficientSection kCoefficientSections[] = {
    {"SCALING_COEFFICIENTS", true},      {"LONGITUDINAL_COEFFICIENTS", false}, {"LATERAL_COEFFICIENTS", false},
    {"ALIGNING_COEFFICIENTS", false},    {"OVERTURNING_COEFFICIENTS", false},  {"ROLLING_COEFFICIENTS", false},
};

// One unit name of [UNITS] and its factor to SI.
struct UnitName {
    std::string_view name;
    double to_si;
};
constexpr double kDegree = std::numbers::pi / 180.0;
constexpr UnitName kLengthUnits[] = {{"meter", 1.0},      {"metre", 1.0},   {"m", 1.0},       {"millimeter", 1e-3},
                                     {"millimetre", 1e-3}, {"mm", 1e-3},    {"centimeter", 1e-2}, {"cm", 1e-2},
                                     {"kilometer", 1e3},   {"km", 1e3},     {"inch", 0.0254}, {"in", 0.0254},
                                     {"foot", 0.3048},     {"feet", 0.3048}, {"ft", 0.3048}};
constexpr UnitName kForceUnits[] = {{"newton", 1.0}, {"n", 1.0}, {"kilonewton", 1e3}, {"kn", 1e3},
                                    {"pound_force", 4.4482216152605}, {"lbf", 4.4482216152605},
                                    {"kilogram_force", 9.80665}, {"kgf", 9.80665}};
constexpr UnitName kAngleUnits[] = {{"radians", 1.0}, {"radian", 1.0}, {"rad", 1.0},
                                    {"degrees", kDegree}, {"degree", kDegree}, {"deg", kDegree}};
constexpr UnitName kTimeUnits[] = {{"second", 1.0}, {"seconds", 1.0}, {"sec", 1.0}, {"s", 1.0},
                                   {"millisecond", 1e-3}, {"ms", 1e-3}, {"minute", 60.0}, {"min", 60.0},
                                   {"hour", 3600.0}, {"h", 3600.0}};
constexpr UnitName kPressureUnits[] = {{"pascal", 1.0}, {"pa", 1.0}, {"kilopascal", 1e3}, {"kpa", 1e3},
                                       {"megapascal", 1e6}, {"mpa", 1e6}, {"bar", 1e5}, {"psi", 6894.757293168}};

std::string unit_list(std::span<const UnitName> units) {
    std::string out;
    for (const UnitName& u : units) out += (out.empty() ? "'" : ", '") + std::string(u.name) + "'";
    return out;
}

// The factor of [UNITS] KEY; the SI unit when the key is absent.
double unit_factor(const TirFile& f, std::string_view key, std::span<const UnitName> units) {
    const TirValue* v = f.find("UNITS", key);
    if (v == nullptr) return 1.0;
    for (const UnitName& u : units) {
        if (lowercase(v->text) == u.name) return u.to_si;
    }
    throw f.error_at("UNITS", key, "unknown unit '" + v->text + "' (expected one of " + unit_list(units) + ")");
}

struct Units {
    double length, force, angle, time, pressure;
};

Units units_of(const TirFile& f) {
    Units u{};
    u.length = unit_factor(f, "LENGTH", kLengthUnits);
    u.force = unit_factor(f, "FORCE", kForceUnits);
    u.angle = unit_factor(f, "ANGLE", kAngleUnits);
    u.time = unit_factor(f, "TIME", kTimeUnits);
    // No PRESSURE key: force per length squared, as the file's other units.
    u.pressure = f.find("UNITS", "PRESSURE") ? unit_factor(f, "PRESSURE", kPressureUnits)
                                             : u.force / (u.length * u.length);
    return u;
}

void check_fittyp(const TirFile& f) {
    const std::string t = f.text("MODEL", "FITTYP", "the Magic Formula version");
    const std::optional<double> v = parse_number(t);
    if (v && (*v == 61.0 || *v == 62.0)) return;
    throw f.error_at("MODEL", "FITTYP",
                     "FITTYP " + t +
                         " is not supported: expected 61 (MF 6.1) or 62 (MF 6.2); 5.x and PAC2002 files "
                         "(FITTYP 5, 6, 21, ...) use other equations");
}

double positive(const TirFile& f, std::string_view section, std::string_view key, double factor) {
    const double x = f.number(section, key, kNeeded) * factor;
    if (!(x > 0.0)) throw f.error_at(section, key, "expected a number > 0, got " + f.find(section, key)->text);
    return x;
}

template <class Group, std::size_t N>
void read_fields(const TirFile& f, std::string_view section, Group& group, const TirField<Group> (&fields)[N]) {
    for (const TirField<Group>& field : fields) group.*field.member = f.number(section, field.key, kNeeded);
}

template <class Group, std::size_t N>
bool is_field(std::string_view key, const TirField<Group> (&fields)[N]) {
    for (const TirField<Group>& field : fields) {
        if (field.key == key) return true;
    }
    return false;
}

bool is_known_key(std::string_view section, std::string_view key) {
    for (std::string_view k : kIgnoredKeys) {
        if (k == key) return true;
    }
    if (section == "SCALING_COEFFICIENTS") {
        for (const MF6ScalingField& s : kScaling) {
            if (s.name == key) return true;
        }
        return false;
    }
    if (section == "LONGITUDINAL_COEFFICIENTS") return is_field(key, kLongitudinal);
    if (section == "LATERAL_COEFFICIENTS") return is_field(key, kLateral);
    if (section == "ALIGNING_COEFFICIENTS") return is_field(key, kAligning);
    if (section == "OVERTURNING_COEFFICIENTS") return is_field(key, kOverturning);
    return section == "ROLLING_COEFFICIENTS" && is_field(key, kRolling);
}

void reject_unknown_keys(const TirFile& f) {
    for (const CoefficientSection& s : kCoefficientSections) {
        const TirFile::Section* section = f.section(s.name);
        if (section == nullptr) {
            if (s.optional) continue;
            throw InputError(f.file() + ": missing section [" + std::string(s.name) + "] (" + std::string(kNeeded) +
                             ")");
        }
        for (const auto& [key, value] : *section) {
            if (!is_known_key(s.name, key)) {
                throw f.error_at(s.name, key, "unknown key in a section the MF 6.1/6.2 equations read (docs/tir.md)");
            }
        }
    }
}

// A validity range [min, max], converted, with min < max.
void read_range(const TirFile& f, std::string_view section, std::string_view min_key, std::string_view max_key,
                double factor, double& lo, double& hi) {
    lo = f.number(section, min_key, "a validity range") * factor;
    hi = f.number(section, max_key, "a validity range") * factor;
    if (!(lo < hi)) {
        throw f.error_at(section, max_key, "expected a number > " + std::string(min_key) + " (" +
                                               f.find(section, min_key)->text + "), got " +
                                               f.find(section, max_key)->text);
    }
}

tyre::MF6Params params_of(const TirFile& f) {
    check_fittyp(f);
    const Units u = units_of(f);
    tyre::MF6Params p;
    p.model.FITTYP = static_cast<int>(f.number("MODEL", "FITTYP", kNeeded));
    p.model.LONGVL = positive(f, "MODEL", "LONGVL", u.length / u.time);
    p.model.UNLOADED_RADIUS = positive(f, "DIMENSION", "UNLOADED_RADIUS", u.length);
    p.model.FNOMIN = positive(f, "VERTICAL", "FNOMIN", u.force);
    p.model.NOMPRES = positive(f, "OPERATING_CONDITIONS", "NOMPRES", u.pressure);
    p.model.INFLPRES = positive(f, "OPERATING_CONDITIONS", "INFLPRES", u.pressure);
    tyre::MF6Ranges& r = p.ranges;
    read_range(f, "VERTICAL_FORCE_RANGE", "FZMIN", "FZMAX", u.force, r.FZMIN, r.FZMAX);
    read_range(f, "LONG_SLIP_RANGE", "KPUMIN", "KPUMAX", 1.0, r.KPUMIN, r.KPUMAX);
    read_range(f, "SLIP_ANGLE_RANGE", "ALPMIN", "ALPMAX", u.angle, r.ALPMIN, r.ALPMAX);
    read_range(f, "INCLINATION_ANGLE_RANGE", "CAMMIN", "CAMMAX", u.angle, r.CAMMIN, r.CAMMAX);
    reject_unknown_keys(f);
    for (const MF6ScalingField& s : kScaling) {
        if (const auto x = f.number_if_present("SCALING_COEFFICIENTS", s.name)) p.scaling.*s.member = *x;
    }
    // The equations divide by these two.
    for (std::string_view key : {"LFZO", "LMUY"}) {
        if (f.find("SCALING_COEFFICIENTS", key) &&
            !(f.number("SCALING_COEFFICIENTS", key, kNeeded) > 0.0)) {
            throw f.error_at("SCALING_COEFFICIENTS", key,
                             "expected a number > 0, got " + f.find("SCALING_COEFFICIENTS", key)->text);
        }
    }
    read_fields(f, "LONGITUDINAL_COEFFICIENTS", p.longitudinal, kLongitudinal);
    read_fields(f, "LATERAL_COEFFICIENTS", p.lateral, kLateral);
    read_fields(f, "ALIGNING_COEFFICIENTS", p.aligning, kAligning);
    read_fields(f, "OVERTURNING_COEFFICIENTS", p.overturning, kOverturning);
    read_fields(f, "ROLLING_COEFFICIENTS", p.rolling, kRolling);
    return p;
}

}  // namespace

tyre::MF6Params tir_params_from_text(const std::string& text, const std::string& name) {
    tyre::MF6Params p = params_of(parse_tir_text(text, name));
    p.file = name;
    return p;
}

tyre::MF6Params load_tir_params(const std::string& path) {
    tyre::MF6Params p = params_of(read_tir_file(path));
    p.file = path;
    return p;
}

tyre::Tyre tir_tyre(const std::string& path, double crown_radius_m) {
    tyre::Tyre t;
    t.kind = tyre::TyreModelKind::tir;
    t.mf6 = load_tir_params(path);
    t.name = std::filesystem::path(path).filename().string();
    t.source = path;
    t.geometry.outer_radius_m = t.mf6.model.UNLOADED_RADIUS;
    if (!(crown_radius_m >= 0.0 && crown_radius_m < t.geometry.outer_radius_m)) {
        throw InputError(path + ": crown radius: expected a number >= 0 and < UNLOADED_RADIUS (" +
                         format_number(t.geometry.outer_radius_m) + "), got " + format_number(crown_radius_m));
    }
    t.geometry.crown_radius_m = crown_radius_m;
    return t;
}

std::span<const MF6ScalingField> mf6_scaling_fields() { return kScaling; }

std::string describe_range_violation(const tyre::TirRangeViolation& v) {
    constexpr std::array<std::string_view, 4> what{"load", "kappa", "slip angle", "camber"};
    constexpr std::array<std::string_view, 4> unit{" N", "", " rad", " rad"};
    const int i = static_cast<int>(v.input);
    return std::string(what[i]) + " " + format_significant(v.value, 6) + std::string(unit[i]) + " outside " +
           std::string(tyre::tir_range_keys(v.input)) + " [" + format_number(v.lo) + ", " + format_number(v.hi) + "]";
}

namespace {
constexpr std::array<std::pair<std::string_view, tyre::TirRangeMode>, 3> kRangeModes{{
    {"extrapolate", tyre::TirRangeMode::extrapolate},
    {"clamp", tyre::TirRangeMode::clamp},
    {"error", tyre::TirRangeMode::error},
}};
}  // namespace

tyre::TirRangeMode tir_range_mode_named(std::string_view name) {
    for (const auto& [n, mode] : kRangeModes) {
        if (n == name) return mode;
    }
    throw InputError("unknown validity mode '" + std::string(name) + "' (expected extrapolate, clamp or error)");
}

std::string_view tir_range_mode_name(tyre::TirRangeMode mode) {
    for (const auto& [n, m] : kRangeModes) {
        if (m == mode) return n;
    }
    return "extrapolate";
}

}  // namespace steadyturn::io
