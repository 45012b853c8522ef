// `steadyturn trim` and `steadyturn sweep` end to end: the trim prints the
// point with its target; an unreachable target is a status with exit 0; bad
// units are one error line with exit 2; the sweep of seed 001 Figures 16-18
// (points A and B, front LKYC 0.9 / 1.0 / 1.1) gives 6 rows whose steer
// falls as the front camber stiffness rises.

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>

#include "support/csv_text.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn {
namespace {

using test::csv_rows;
using test::run_command;

int line_count(const std::string& text) {
    int n = 0;
    for (const char c : text) n += c == '\n' ? 1 : 0;
    return n;
}

TEST(TrimCli, CsvHoldsTheTargetAndThePoint) {
    const auto r = run_command({STEADYTURN_BINARY, "trim", "--speed", "40km/h", "--radius", "30m", "--format", "csv"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = csv_rows(r.out);
    ASSERT_EQ(rows.size(), 1u);
    const auto& row = rows.front();
    EXPECT_EQ(row.at("trim_status"), "trimmed");
    EXPECT_EQ(row.at("target"), "40km/h@30m");
    EXPECT_EQ(row.at("status"), "solved");
    // 15 significant digits are printed; the trim meets 1e-10 relative.
    EXPECT_NEAR(std::stod(row.at("speed_kmh")), 40.0, 40.0 * 1e-10);
    EXPECT_NEAR(std::stod(row.at("radius_m")), 30.0, 30.0 * 1e-10);
    EXPECT_GT(std::stod(row.at("roll_deg")), 0.0);
}

TEST(TrimCli, SpeedAndRollInJson) {
    const auto r =
        run_command({STEADYTURN_BINARY, "trim", "--speed", "11.8m/s", "--roll", "34.36deg", "--format", "json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("\"trim_status\": \"trimmed\""), std::string::npos);
    EXPECT_NE(r.out.find("\"target_radius_m\": null"), std::string::npos);
    EXPECT_NE(r.out.find("\"roll_deg\": 34.36,"), std::string::npos);
}

TEST(TrimCli, UnreachableTargetIsAStatusNotAnError) {
    const auto r = run_command({STEADYTURN_BINARY, "trim", "--speed", "100km/h", "--radius", "20m"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    EXPECT_NE(r.out.find("trim_status              no_trim"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("trim_reason              tyre_saturated_rear"), std::string::npos) << r.out;
}

TEST(TrimCli, BadUnitsAreOneErrorLine) {
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--speed", "40", "--radius", "30m"},
         "steadyturn: error: --speed '40': expected a speed with its unit (m/s, km/h, mph), e.g. 40km/h\n"},
        {{"--speed", "40km/h", "--radius", "30km/h"},
         "steadyturn: error: --radius '30km/h': expected a length with its unit (m), e.g. 30m\n"},
        {{"--speed", "40knots", "--radius", "30m"},
         "steadyturn: error: --speed '40knots': unknown unit 'knots' (expected one of s, ms, m, m/s, km/h, mph, deg, rad, "
         "deg/s, rad/s, g, m/s^2)\n"},
        {{"--speed", "40km/h"}, "steadyturn: error: give exactly two of --speed, --radius and --roll (got 1)\n"},
        {{"--radius", "30m", "--roll", "0deg"},
         "steadyturn: error: --roll '0deg': the roll must not be 0 (no turn is trimmed upright)\n"},
    };
    for (const auto& [args, message] : cases) {
        std::vector<std::string> argv{STEADYTURN_BINARY, "trim"};
        argv.insert(argv.end(), args.begin(), args.end());
        const auto r = run_command(argv);
        EXPECT_EQ(r.exit_code, 2) << message;
        EXPECT_EQ(r.err, message);
        EXPECT_EQ(r.out, "");
    }
}

TEST(SweepCli, SeedPointsAAndBWithFrontCamberStiffnessGiveSixRows) {
    const auto r = run_command({STEADYTURN_BINARY, "sweep", "--set", "front.LKYC=0.9,1.0,1.1", "--trim", "40km/h@30m",
                                "--trim", "60km/h@40m"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = csv_rows(r.out);
    ASSERT_EQ(rows.size(), 6u);
    // Rows: LKYC slowest, then the targets in their order.
    std::map<std::string, std::vector<double>> steer;  // target → steer for LKYC 0.9, 1.0, 1.1
    for (const auto& row : rows) {
        EXPECT_EQ(row.at("trim_status"), "trimmed");
        steer[row.at("target")].push_back(std::stod(row.at("steer_deg")));
    }
    EXPECT_EQ(rows[0].at("front.LKYC"), "0.9");
    EXPECT_EQ(rows[5].at("front.LKYC"), "1.1");
    // Seed 001 Figures 16-18 and MODEL.md §10: more front camber stiffness
    // needs less steer for the same speed and radius.
    for (const char* target : {"40km/h@30m", "60km/h@40m"}) {
        ASSERT_EQ(steer[target].size(), 3u);
        EXPECT_GT(steer[target][0], steer[target][1]) << target;
        EXPECT_GT(steer[target][1], steer[target][2]) << target;
    }
}

TEST(SweepCli, TableIsAHeaderAndOneLinePerTrim) {
    const auto r = run_command({STEADYTURN_BINARY, "sweep", "--set", "front.LKYC=0.9,1.0,1.1", "--trim", "40km/h@30m",
                                "--trim", "60km/h@40m", "--format", "table"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(line_count(r.out), 7);
    EXPECT_EQ(r.out.rfind("front.LKYC  target", 0), 0u) << r.out;
}

// Tables are for people (issue 12 item 4): the trim's and the modes' cells
// of `sweep --stability --format table` show at most 6 significant digits,
// like the point's columns beside them (before: 15).
TEST(SweepCli, StabilityTableShowsReadableDigits) {
    const auto r = run_command({STEADYTURN_BINARY, "sweep", "--set", "front.LKYC=0.9,1.1", "--trim", "60km/h@30deg",
                                "--stability", "--format", "table"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    std::istringstream lines(r.out);
    std::string line, word;
    std::getline(lines, line);  // the header
    int numbers = 0;
    while (std::getline(lines, line)) {
        std::istringstream words(line);
        while (words >> word) {
            std::string digits;
            for (char c : word.substr(0, word.find_first_of("eE"))) {
                if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
            }
            if (digits.empty() || !(std::isdigit(static_cast<unsigned char>(word[0])) || word[0] == '-')) continue;
            ++numbers;
            const std::size_t first = digits.find_first_not_of('0');
            const std::size_t significant = first == std::string::npos ? 0 : digits.size() - first;
            EXPECT_LE(significant, 6u) << word << " in " << line;
        }
    }
    EXPECT_GT(numbers, 20);
}

TEST(SweepCli, FullFactorialOfMotorcycleParameters) {
    const auto r = run_command({STEADYTURN_BINARY, "sweep", "--set", "bike.rider.mass_kg=60,90", "--set",
                                "bike.geometry.trail_m=0.09:0.12:0.03", "--trim", "40km/h@30m"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = csv_rows(r.out);
    ASSERT_EQ(rows.size(), 4u);
    EXPECT_EQ(rows[1].at("bike.rider.mass_kg"), "60");
    EXPECT_EQ(rows[1].at("bike.geometry.trail_m"), "0.12");
    // A heavier rider raises the mass centre: more roll for the same turn.
    EXPECT_GT(std::stod(rows[2].at("roll_deg")), 0.0);
    EXPECT_NE(rows[0].at("roll_deg"), rows[2].at("roll_deg"));
}

TEST(SweepCli, BadParametersAreOneErrorLine) {
    const std::vector<std::pair<std::string, std::string>> cases{
        {"front.LKYC=-1", "steadyturn: error: front.LKYC = -1: magic_formula.scaling.LKYC: expected a number in [0.001, 1000], got -1\n"},
        {"middle.LKYC=1", "steadyturn: error: --set 'middle.LKYC': expected bike.<key path>, front.<tyre parameter>, "
                          "rear.<tyre parameter> or rider.lean_in_deg|offset_in_m, e.g. front.LKYC or "
                          "bike.geometry.trail_m\n"},
        {"bike.rear_frame.mass_kg=100",
         "steadyturn: error: params/sport-touring-650.yaml: rear_frame is given as parts, so 'rear_frame.mass_kg' is "
         "not in the file: set a part's value, e.g. rear_frame.parts.0.mass_kg (parts count from 0)\n"},
        {"front.LKYC", "steadyturn: error: --set 'front.LKYC': expected PARAMETER=VALUES, e.g. front.LKYC=0.9,1.0,1.1\n"},
    };
    for (const auto& [set, message] : cases) {
        const auto r = run_command({STEADYTURN_BINARY, "sweep", "--set", set, "--trim", "40km/h@30m"});
        EXPECT_EQ(r.exit_code, 2) << set;
        EXPECT_EQ(r.err, message);
    }
}

TEST(SweepCli, MapPerVariantWithTheMapCommandsCsv) {
    const test::TempDir dir;
    const auto r = test::run_command({STEADYTURN_BINARY, "sweep", "--map", "--set", "front.LKYC=0.9,1.1", "--roll",
                                      "20:30:5", "--steer", "1:2:0.5", "-o", dir.path().string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    for (const char* name : {"map_front.LKYC=0.9.csv", "map_front.LKYC=1.1.csv"}) {
        const std::string text = test::read_text(dir.file(name));
        EXPECT_EQ(csv_rows(text).size(), 9u) << name;  // 3 rolls x 3 steers
        EXPECT_NE(text.find("--set front.LKYC="), std::string::npos) << name;
    }
}

}  // namespace
}  // namespace steadyturn
