#include "io/root_format.hpp"

#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "io/number_text.hpp"
#include "io/text_table.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

struct RootColumn {
    const char* name;
    double (*value)(const solver::FoundRoot&);
};

// The evidence of each root, in the units of `point`'s columns.
constexpr std::array<RootColumn, 14> kNumbers{{
    {"omega_squared_per_s2", [](const solver::FoundRoot& r) { return r.omega_squared_per_s2; }},
    {"speed_kmh", [](const solver::FoundRoot& r) { return r.point.speed_mps * kKmhPerMps; }},
    {"radius_m", [](const solver::FoundRoot& r) { return r.point.radius_m; }},
    {"slip_rear_deg", [](const solver::FoundRoot& r) { return r.point.rear.slip_rad / kRadPerDeg; }},
    {"slip_front_deg", [](const solver::FoundRoot& r) { return r.point.front.slip_rad / kRadPerDeg; }},
    {"kappa_rear", [](const solver::FoundRoot& r) { return r.point.rear.kappa; }},
    {"kappa_front", [](const solver::FoundRoot& r) { return r.point.front.kappa; }},
    {"load_rear_N", [](const solver::FoundRoot& r) { return r.point.rear.load_N; }},
    {"load_front_N", [](const solver::FoundRoot& r) { return r.point.front.load_N; }},
    {"lateral_rear_N", [](const solver::FoundRoot& r) { return r.point.rear.lateral_force_N; }},
    {"lateral_front_N", [](const solver::FoundRoot& r) { return r.point.front.lateral_force_N; }},
    {"steer_torque_Nm", [](const solver::FoundRoot& r) { return r.point.steer_torque_Nm; }},
    {"drive_torque_Nm", [](const solver::FoundRoot& r) { return r.point.drive_torque_Nm; }},
    {"residual_norm", [](const solver::FoundRoot& r) { return r.point.residual_norm; }},
}};

constexpr std::array<const char*, 6> kTextNames{"root", "answer", "why_not_answer", "found_by", "status", "reason"};

std::vector<std::string> text_cells(const solver::FoundRoot& r, std::size_t index) {
    return {std::to_string(index + 1),
            r.why_not == solver::NotAnswer::none ? "yes" : "no",
            std::string(r.why_not_text()),
            std::string(solver::to_string(r.found_by)),
            std::string(solver::to_string(r.point.status)),
            std::string(solver::to_string(r.point.reason))};
}

void write_csv(std::ostream& out, const solver::RootListing& l, int digits) {
    const char* separator = "";
    for (const char* name : kTextNames) {
        out << separator << name;
        separator = ",";
    }
    for (const RootColumn& c : kNumbers) out << ',' << c.name;
    out << '\n';
    for (std::size_t i = 0; i < l.roots.size(); ++i) {
        separator = "";
        for (const std::string& t : text_cells(l.roots[i], i)) {
            out << separator << t;
            separator = ",";
        }
        for (const RootColumn& c : kNumbers) out << ',' << finite_or_empty(c.value(l.roots[i]), digits);
        out << '\n';
    }
}

void write_json(std::ostream& out, const solver::RootListing& l, int digits) {
    std::ostringstream point;
    write_point(point, l.answer, PointFormat::json, {}, digits);
    std::string object = point.str();
    while (!object.empty() && object.back() == '\n') object.pop_back();
    // The point's object as `point` prints it, indented one level.
    std::string indented;
    for (const char ch : object) {
        indented += ch;
        if (ch == '\n') indented += "  ";
    }
    out << "{\n  \"point\": " << indented << ",\n  \"roots\": [";
    for (std::size_t i = 0; i < l.roots.size(); ++i) {
        out << (i == 0 ? "\n" : ",\n") << "    {";
        const std::vector<std::string> texts = text_cells(l.roots[i], i);
        for (std::size_t k = 0; k < texts.size(); ++k) {
            out << (k == 0 ? "" : ", ") << '"' << kTextNames[k] << "\": ";
            if (k == 0) {
                out << texts[k];
            } else {
                out << '"' << texts[k] << '"';
            }
        }
        for (const RootColumn& c : kNumbers) {
            const std::string cell = finite_or_empty(c.value(l.roots[i]), digits);
            out << ", \"" << c.name << "\": " << (cell.empty() ? "null" : cell);
        }
        out << '}';
    }
    out << (l.roots.empty() ? "]\n}\n" : "\n  ]\n}\n");
}

void write_table(std::ostream& out, const solver::RootListing& l) {
    write_point(out, l.answer, PointFormat::table);
    TextTable table;
    for (const char* name : kTextNames) table.header.emplace_back(name);
    for (const RootColumn& c : kNumbers) table.header.emplace_back(c.name);
    for (std::size_t i = 0; i < l.roots.size(); ++i) {
        std::vector<std::string> row = text_cells(l.roots[i], i);
        for (const RootColumn& c : kNumbers) row.push_back(readable_number(c.value(l.roots[i])));
        table.rows.push_back(std::move(row));
    }
    out << "\nroots found at this roll and steer (" << l.roots.size()
        << "; the roots found, not a proof that there are no others):\n";
    write_text_table(out, table);
}

}  // namespace

void write_root_listing(std::ostream& out, const solver::RootListing& listing, PointFormat format, int digits) {
    switch (format) {
        case PointFormat::table: write_table(out, listing); break;
        case PointFormat::json: write_json(out, listing, digits); break;
        case PointFormat::csv: write_csv(out, listing, digits); break;
    }
}

}  // namespace steadyturn::io
