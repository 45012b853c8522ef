// `steadyturn compare` end to end on the measured point of seed 001 (Figure
// 14, lap 14: roll 34.36 deg, steer 3.02 deg, front wheel speed 42.5 km/h on
// the 20 m circle) as a one-segment AiM export, and plots/plot_compare.py
// overlaying it on a map as seed 001 Figure 15 does.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "support/csv_text.hpp"
#include "support/files.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn {
namespace {

using test::run_command;

// 3 s at 20 Hz of the seed's point, constant, with the circle's radius.
std::string seed_point_log() {
    std::ostringstream s;
    s << "\"Format\",\"AiM CSV File\"\n\"Session\",\"FEI University campus, lap 14\"\n\"Sample Rate\",\"20\"\n\n"
      << "\"Time\",\"GPS Speed\",\"Roll\",\"Steer\",\"GPS Radius\"\n\"s\",\"km/h\",\"deg\",\"deg\",\"m\"\n";
    for (int k = 0; k <= 60; ++k) s << '"' << 0.05 * k << "\",\"42.5\",\"34.36\",\"3.02\",\"20\"\n";
    return s.str();
}

TEST(CompareCli, SeedMeasuredPointEndToEnd) {
    const test::TempDir dir;
    const std::string log = dir.write("lap14.csv", seed_point_log());
    const auto r = run_command({STEADYTURN_BINARY, "compare", "--log", log});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("# segments: 1 (trimmed 1)\n"), std::string::npos) << r.out;
    const auto rows = test::csv_rows(r.out);
    ASSERT_EQ(rows.size(), 1u);
    const auto& row = rows.front();
    EXPECT_EQ(row.at("trim_status"), "trimmed");
    EXPECT_NEAR(std::stod(row.at("roll_deg")), 34.36, 1e-9);
    EXPECT_NEAR(std::stod(row.at("speed_kmh")), 42.5, 1e-9);
    EXPECT_NEAR(std::stod(row.at("steer_meas_deg")), 3.02, 1e-9);
    EXPECT_NEAR(std::stod(row.at("radius_meas_m")), 20.0, 1e-9);
    const double predicted = std::stod(row.at("steer_pred_deg"));
    EXPECT_NEAR(std::stod(row.at("steer_residual_deg")), 3.02 - predicted, 1e-9);
    // The default bike is not the seed's Bandit (MODEL.md §10: report what
    // the model gives); the prediction must still be a turn of the same
    // sense and size: a few degrees of steer, a radius of tens of metres.
    EXPECT_GT(predicted, 1.0);
    EXPECT_LT(predicted, 4.0);
    EXPECT_GT(std::stod(row.at("radius_pred_m")), 15.0);
    EXPECT_LT(std::stod(row.at("radius_pred_m")), 35.0);

    const auto table = run_command({STEADYTURN_BINARY, "compare", "--log", log, "--output-format", "table"});
    ASSERT_EQ(table.exit_code, 0) << table.err;
    EXPECT_NE(table.out.find("segment  start_s"), std::string::npos) << table.out;
}

TEST(CompareCli, PlotOverlaysTheSegmentOnAMap) {
    const test::TempDir dir;
    const std::string segments = dir.file("segments.csv");
    ASSERT_EQ(run_command({STEADYTURN_BINARY, "compare", "--log", dir.write("lap14.csv", seed_point_log()), "-o",
                           segments})
                  .exit_code,
              0);
    // A small map around the point (roll 25-45 deg, steer 1-4 deg).
    const std::string map = dir.file("map.csv");
    const auto m = run_command({STEADYTURN_BINARY, "map", "--roll", "25:45:2.5", "--steer", "1:4:0.25", "-o", map});
    ASSERT_EQ(m.exit_code, 0) << m.err;
    const std::string png = dir.file("compare.png");
    const auto p = run_command({STEADYTURN_PYTHON, test::source_path("plots/plot_compare.py"), map, segments, "-o", png});
    ASSERT_EQ(p.exit_code, 0) << p.err;
    EXPECT_GT(std::filesystem::file_size(png), 10'000u);

    const auto bad = run_command({STEADYTURN_PYTHON, test::source_path("plots/plot_compare.py"), segments, segments,
                                  "-o", png});
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_EQ(bad.err, "plot_compare.py: error: " + segments + ": missing column(s) status, steer_deg, radius_m\n");
}

}  // namespace
}  // namespace steadyturn
