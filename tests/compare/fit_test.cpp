// `steadyturn fit` recovers a known parameter from a synthetic log made from
// the model with front LKYC = 1.1 (tests/support/synthetic_log.hpp): noisy
// plateaus, ramps between them, a left-hand turn among them.
//
// Tolerance: 0.01 on LKYC. The log's steer noise (0.05 deg per sample, ~200
// samples per segment) leaves ~0.0035 deg on each segment's mean steer, and
// the steer falls by ~2 deg per unit of LKYC at these turns (the sweep of
// seed points A and B: 2.10 / 1.90 / 1.69 deg for 0.9 / 1.0 / 1.1), so three
// segments determine LKYC to ~0.001 (the fit's own standard error says as
// much); the roll and speed noise on the means, and the ramp ends inside
// the segments, add as much again. 0.01 is ten of those, and ten times
// finer than the ±0.1 steps whose effect seed 001 Figures 17-18 study.

#include <gtest/gtest.h>

#include <sstream>

#include "io/tyre_loader.hpp"
#include "io/vehicle_loader.hpp"
#include "support/files.hpp"
#include "support/run_command.hpp"
#include "support/synthetic_log.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn {
namespace {

constexpr double kTrueLKYC = 1.1;
constexpr double kRecoveryTolerance = 0.01;

std::string synthetic_log_file(const test::TempDir& dir) {
    auto v = io::load_vehicle_file(test::source_path("params/sport-touring-650.yaml")).vehicle;
    io::set_tyre_parameter(v.front_wheel.tyre, "LKYC", kTrueLKYC);
    return dir.write("run.csv", test::synthetic_log(v, {{20.0, 40.0, 4.0}, {35.0, 45.0, 4.0}, {-28.0, 50.0, 4.0}}).csv);
}

// The report's parameter row of `name`, split at commas.
std::vector<std::string> parameter_row(const std::string& report, const std::string& name) {
    std::istringstream in(report);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(name + ",", 0) != 0) continue;
        std::vector<std::string> cells;
        std::istringstream s(line);
        for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
        return cells;
    }
    return {};
}

TEST(FitCli, RecoversFrontCamberStiffness) {
    const test::TempDir dir;
    const std::string log = synthetic_log_file(dir);
    const std::string out = dir.file("fitted");
    const auto r = test::run_command({STEADYTURN_BINARY, "fit", "--log", log, "--free", "front.LKYC", "--write", out});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    // parameter,start,fitted,lower,upper,standard_error,correlation
    const auto row = parameter_row(r.out, "front.LKYC");
    ASSERT_EQ(row.size(), 7u) << r.out;
    const double fitted = std::stod(row[2]);
    const double standard_error = std::stod(row[5]);
    EXPECT_NEAR(fitted, kTrueLKYC, kRecoveryTolerance) << r.out;
    EXPECT_GT(standard_error, 0.0);
    EXPECT_LT(standard_error, kRecoveryTolerance);
    EXPECT_NE(r.out.find("# segments: 3,"), std::string::npos) << r.out;

    // --write: the bike file names the fitted front tyre beside it and the
    // original rear tyre; only the LKYC line differs.
    const auto fitted_bike = io::load_vehicle_file(out + "/sport-touring-650.yaml");
    EXPECT_EQ(fitted_bike.vehicle.front_wheel.tyre.magic.scaling.LKYC, fitted);
    EXPECT_EQ(fitted_bike.vehicle.rear_wheel.tyre.magic.scaling.LKYC, 1.0);
    const std::string original = test::read_text(test::source_path("tyres/sharp2004-120-70-front.yaml"));
    EXPECT_EQ(test::replace_line(original, "    LKYC:", "    LKYC: " + row[2]),
              test::read_text(out + "/sharp2004-120-70-front.yaml"));
}

TEST(FitCli, BadFreeParameterIsOneErrorLine) {
    const test::TempDir dir;
    const std::string log = synthetic_log_file(dir);
    const auto r = test::run_command({STEADYTURN_BINARY, "fit", "--log", log, "--free", "front.LKYC,front.LKYC"});
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err, "steadyturn: error: --free: 'front.LKYC' given twice\n");
    const auto b = test::run_command(
        {STEADYTURN_BINARY, "fit", "--log", log, "--free", "front.LKYC", "--bounds", "front.LKYC=1.2:1.5"});
    EXPECT_EQ(b.exit_code, 2);
    EXPECT_EQ(b.err, "steadyturn: error: --bounds 'front.LKYC=1.2:1.5': expected LOWER:UPPER with LOWER < UPPER "
                     "around the start 1\n");
}

}  // namespace
}  // namespace steadyturn
