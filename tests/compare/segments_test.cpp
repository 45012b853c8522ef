// Segment search (solver/segments.hpp) on a synthetic log made from the
// model (tests/support/synthetic_log.hpp): noisy plateaus joined by ramps.
// Each plateau gives one segment, a left-hand one included; the ramps and
// the upright running give none; the segment edges lie where the ramps
// leave the spread limits.

#include <gtest/gtest.h>

#include "io/log_reader.hpp"
#include "io/tyre_loader.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/compare.hpp"
#include "solver/segments.hpp"
#include "support/files.hpp"
#include "support/reference_vehicles.hpp"
#include "support/synthetic_log.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn {
namespace {

// A ramp moves the roll by about 7 deg/s here (15 deg over 2 s), the speed by
// 2.5 km/h/s: it stays within the spread limits for at most ~0.2 s at each end.
constexpr double kEdgeTolerance_s = 0.3;

TEST(Segments, OneSegmentPerPlateauNoneForTransients) {
    const auto v = io::load_vehicle_file(test::source_path("params/sport-touring-650.yaml")).vehicle;
    const std::vector<test::Plateau> plateaus{{20.0, 40.0, 4.0}, {35.0, 45.0, 3.0}, {-28.0, 50.0, 4.0}, {12.0, 60.0, 0.5}};
    const test::SyntheticLog log = test::synthetic_log(v, plateaus);
    const test::TempDir dir;
    const io::LogRead read = io::read_log(dir.write("run.csv", log.csv), io::LogOptions{});
    EXPECT_EQ(read.format, io::LogFormat::generic);
    const auto segments = solver::find_segments(read.samples);
    // The last plateau lasts 0.5 s, less than the 1 s minimum: no segment.
    ASSERT_EQ(segments.size(), 3u);
    const auto measured = solver::measure_segments(read.samples, segments);
    for (std::size_t k = 0; k < measured.size(); ++k) {
        EXPECT_NEAR(measured[k].start_s, log.truth[k].start_s, kEdgeTolerance_s) << k;
        EXPECT_NEAR(measured[k].end_s, log.truth[k].end_s, kEdgeTolerance_s) << k;
        // Means of ~200 samples: the noise (0.2 deg) falls to ~0.015 deg; the
        // ramp ends add at most a few hundredths.
        EXPECT_NEAR(measured[k].roll_rad, test::deg(plateaus[k].roll_deg), test::deg(0.1)) << k;
        EXPECT_NEAR(measured[k].steer_rad, test::deg(log.truth[k].steer_deg), test::deg(0.05)) << k;
    }
}

TEST(Segments, ThresholdsDecide) {
    solver::LogSamples log;
    // 3 s at 10 Hz: roll steps from 20 to 22 deg halfway, steer and speed constant.
    for (int i = 0; i <= 30; ++i) {
        log.time_s.push_back(0.1 * i);
        log.roll_rad.push_back(test::deg(i < 15 ? 20.0 : 22.0));
        log.steer_rad.push_back(test::deg(2.0));
        log.speed_mps.push_back(10.0);
    }
    // A 2 deg step breaks the 1.5 deg spread: two segments of 1.4 and 1.5 s.
    EXPECT_EQ(solver::find_segments(log).size(), 2u);
    solver::SegmentCriteria wide;
    wide.max_roll_spread_rad = test::deg(2.5);
    EXPECT_EQ(solver::find_segments(log, wide).size(), 1u);
    solver::SegmentCriteria steep;
    steep.min_abs_roll_rad = test::deg(25.0);
    EXPECT_TRUE(solver::find_segments(log, steep).empty());
}

}  // namespace
}  // namespace steadyturn
