#include "io/log_samples_csv.hpp"

#include <cmath>

#include "io/number_text.hpp"
#include "io/units.hpp"

namespace steadyturn::io {
namespace {

// Samples as logged: 9 significant digits hold any logger's resolution.
constexpr int kDigits = 9;

struct SampleColumn {
    const char* name;
    std::vector<double> solver::LogSamples::*channel;
    double scale;  // from SI to the column's unit
};

const SampleColumn kSampleColumns[] = {
    {"time_s", &solver::LogSamples::time_s, 1.0},
    {"speed_kmh", &solver::LogSamples::speed_mps, kKmhPerMps},
    {"roll_deg", &solver::LogSamples::roll_rad, 1.0 / kRadPerDeg},
    {"steer_deg", &solver::LogSamples::steer_rad, 1.0 / kRadPerDeg},
    {"radius_m", &solver::LogSamples::radius_m, 1.0},
    {"yaw_rate_degps", &solver::LogSamples::yaw_rate_radps, 1.0 / kRadPerDeg},
    {"lat_acc_mps2", &solver::LogSamples::lateral_acceleration_mps2, 1.0},
    {"heading_deg", &solver::LogSamples::heading_rad, 1.0 / kRadPerDeg},
};

}  // namespace

void write_log_samples(std::ostream& out, const solver::LogSamples& log,
                       const std::vector<solver::SegmentMeasurement>& segments) {
    std::vector<std::size_t> segment_of(log.size(), 0);
    for (std::size_t s = 0; s < segments.size(); ++s) {
        for (std::size_t k = segments[s].segment.first; k <= segments[s].segment.last; ++k) segment_of[k] = s + 1;
    }
    for (const SampleColumn& c : kSampleColumns) out << c.name << ',';
    out << "segment\n";
    for (std::size_t k = 0; k < log.size(); ++k) {
        for (const SampleColumn& c : kSampleColumns) {
            const std::vector<double>& x = log.*(c.channel);
            if (!x.empty() && std::isfinite(x[k])) out << format_significant(x[k] * c.scale, kDigits);
            out << ',';
        }
        out << segment_of[k] << '\n';
    }
}

}  // namespace steadyturn::io
