// `steadyturn map` end to end: its points are `steadyturn point`'s, its bytes
// do not depend on the thread count, its header records where it came from
// and carries the golden column names, and a bad grid is one error line that
// leaves an existing output file alone.

#include <gtest/gtest.h>

#include <cmath>

#include "io/file_hash.hpp"
#include "support/csv_table.hpp"
#include "support/files.hpp"
#include "support/relative.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

namespace steadyturn {
namespace {

using test::CsvTable;
using test::parse_csv_table;
using test::read_text;
using test::run_command;

CsvTable run_map(const test::TempDir& dir, const std::vector<std::string>& options) {
    std::vector<std::string> argv{STEADYTURN_BINARY, "map", "-o", dir.file("map.csv")};
    argv.insert(argv.end(), options.begin(), options.end());
    const auto r = run_command(argv);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");  // no progress bar: standard error is not a terminal
    return parse_csv_table(read_text(dir.file("map.csv")));
}

// Columns whose values are the solver's effort or round-off (residual,
// checks): they differ between any two solves and are not compared.
bool compared(const std::string& name) {
    return name != "status" && name != "reason" && name != "iterations" && name != "residual_evaluations" &&
           name != "residual_norm" && name.rfind("check_", 0) != 0;
}

// Each point of the map, continued from its neighbours, is the steady turn
// `point` finds alone from the rigid guess: 1e-10 relative (both solves are
// polished to ~1e-12; the CSV prints 15 significant digits).
TEST(MapCli, PointsEqualThePointCommand) {
    const test::TempDir dir;
    const CsvTable map = run_map(dir, {"--roll", "10:40:15", "--steer", "1:5:1"});
    ASSERT_EQ(map.rows.size(), 15u);
    for (std::size_t row = 0; row < map.rows.size(); ++row) {
        ASSERT_EQ(map.cell(row, "status"), "solved");
        const auto r = run_command({STEADYTURN_BINARY, "point", "--roll", map.cell(row, "roll_deg"), "--steer",
                                    map.cell(row, "steer_deg"), "--format", "csv"});
        ASSERT_EQ(r.exit_code, 0) << r.err;
        const CsvTable point = parse_csv_table(r.out);
        ASSERT_EQ(point.header, map.header);  // the very columns of `point`
        for (const std::string& name : map.header) {
            if (!compared(name)) continue;
            double largest = 0.0;
            for (std::size_t k = 0; k < map.rows.size(); ++k) largest = std::max(largest, std::abs(std::stod(map.cell(k, name))));
            const double a = std::stod(map.cell(row, name)), b = std::stod(point.cell(0, name));
            EXPECT_LE(test::relative_difference(a, b, test::kZeroFraction * largest), 1e-10)
                << name << " at roll " << map.cell(row, "roll_deg") << " steer " << map.cell(row, "steer_deg");
        }
    }
}

// Negative steer at 40° roll crosses unsolved points; the bytes must still
// be the same for one thread and for three.
TEST(MapCli, OneAndThreeThreadsWriteTheSameBytes) {
    const test::TempDir dir;
    const std::vector<std::string> grid{"--roll", "5:40:2.5", "--steer", "-1:6:0.25"};
    auto run = [&](const std::string& threads, const std::string& name) {
        std::vector<std::string> argv{STEADYTURN_BINARY, "map", "--threads", threads, "-o", dir.file(name)};
        argv.insert(argv.end(), grid.begin(), grid.end());
        const auto r = run_command(argv);
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return read_text(dir.file(name));
    };
    const std::string one = run("1", "one.csv");
    const std::string three = run("3", "three.csv");
    EXPECT_GT(one.size(), 10000u);
    EXPECT_TRUE(one == three) << "the CSV depends on the thread count";
}

// A roll × speed map: the same bytes on 1 and 2 threads, the command in its
// header, `target_speed_kmh` leading the golden columns, and every grid
// coordinate kept for points without a turn (58° roll at 20 km/h is below
// that arc's walking-pace end, 60° has no arc: tyre saturation).
TEST(MapCli, RollSpeedMapHasTheTargetSpeedFirstAndTheSameBytesOnAnyThreads) {
    const test::TempDir dir;
    auto run = [&](const std::string& threads, const std::string& name) {
        const auto r = run_command({STEADYTURN_BINARY, "map", "--threads", threads, "--roll", "50:60:5", "--speed",
                                    "20:200:45km/h", "-o", dir.file(name)});
        EXPECT_EQ(r.exit_code, 0) << r.err;
        return read_text(dir.file(name));
    };
    const std::string one = run("1", "one.csv");
    EXPECT_TRUE(one == run("2", "two.csv")) << "the CSV depends on the thread count";
    const CsvTable map = parse_csv_table(one);
    EXPECT_EQ(map.comments[1],
              "# command: steadyturn map --bike params/sport-touring-650.yaml --roll 50:60:5 --speed 20:200:45km/h "
              "--method newton");
    EXPECT_EQ(map.header_line + "\n",
              "target_speed_kmh," + read_text(test::source_path("tests/golden/map_header.csv")));
    ASSERT_EQ(map.rows.size(), 15u);  // 3 rolls × 5 speeds, roll-major
    for (std::size_t k = 0; k < map.rows.size(); ++k) {
        EXPECT_EQ(std::stod(map.cell(k, "target_speed_kmh")), 20.0 + 45.0 * static_cast<double>(k % 5));
        EXPECT_NE(map.cell(k, "status"), "not_converged");
        if (map.cell(k, "status") == "solved") {
            EXPECT_NEAR(std::stod(map.cell(k, "speed_kmh")) / std::stod(map.cell(k, "target_speed_kmh")) - 1.0, 0.0,
                        1e-12);
        } else {
            EXPECT_NE(map.cell(k, "reason"), "");
            EXPECT_EQ(map.cell(k, "steer_deg"), "");
        }
    }
    EXPECT_EQ(map.cell(14, "roll_deg"), "60");
    EXPECT_EQ(map.cell(14, "reason"), "tyre_saturated_rear");
}

TEST(MapCli, HeaderRecordsProvenanceAndTheGoldenColumns) {
    const test::TempDir dir;
    const CsvTable map = run_map(dir, {"--roll", "10:20:10", "--steer", "2:3:1", "--method", "fixed-point"});
    ASSERT_EQ(map.comments.size(), 5u);
    EXPECT_EQ(map.comments[0], std::string("# steadyturn ") + STEADYTURN_VERSION + " map");
    EXPECT_EQ(map.comments[1],
              "# command: steadyturn map --bike params/sport-touring-650.yaml --roll 10:20:10 --steer 2:3:1 "
              "--method fixed-point");
    const std::vector<std::pair<std::string, std::string>> inputs{
        {"bike", "params/sport-touring-650.yaml"},
        {"rear_tyre", "tyres/sharp2004-180-55-rear.yaml"},
        {"front_tyre", "tyres/sharp2004-120-70-front.yaml"}};
    for (std::size_t k = 0; k < inputs.size(); ++k) {
        const auto& [role, path] = inputs[k];
        EXPECT_EQ(map.comments[2 + k], "# " + role + ": " + path + " fnv1a64 " + io::file_fnv1a64_hex(path));
    }
    // The golden file guards the column names and their order.
    EXPECT_EQ(map.header_line + "\n", read_text(test::source_path("tests/golden/map_header.csv")));
    ASSERT_EQ(map.rows.size(), 4u);  // roll-major: (10, 2), (10, 3), (20, 2), (20, 3)
    EXPECT_EQ(map.cell(1, "roll_deg"), "10");
    EXPECT_EQ(map.cell(1, "steer_deg"), "3");
    EXPECT_EQ(map.cell(2, "roll_deg"), "20");
    EXPECT_NE(std::stoi(map.cell(0, "residual_evaluations")), 0);
}

TEST(MapCli, BadGridIsOneErrorLineAndLeavesTheOutputAlone) {
    const test::TempDir dir;
    const std::string output = dir.write("map.csv", "an earlier map\n");
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--roll", "5:40:0"}, "--roll '5:40:0': step"},
        {{"--steer", "1:6:-0.05"}, "--steer '1:6:-0.05': step"},
        {{"--roll", "40:5:1"}, "--roll '40:5:1': end 5 is below start 40"},
        {{"--steer", "nan:6:1"}, "--steer 'nan:6:1': start"},
        {{"--roll", "5:40"}, "--roll '5:40': expected a range start:end:step"},
        {{"--steer", "0:10:1e-6"}, "--steer '0:10:1e-6': "},
        {{"--roll", "-89:89:0.01", "--steer", "-89:89:0.01"}, "--roll x --steer: 17801 x 17801 = 316875601 points, more than the limit of 100000000"},
        {{"--roll", "0:100:0.1"}, "--roll '0:100:0.1': end: expected a number in (-90, 90), got 100"},
        {{"--method", "secant"}, "--method: expected newton or fixed-point, got 'secant'"},
    };
    for (const auto& [options, message] : cases) {
        std::vector<std::string> argv{STEADYTURN_BINARY, "map", "-o", output};
        argv.insert(argv.end(), options.begin(), options.end());
        const auto r = run_command(argv);
        EXPECT_EQ(r.exit_code, 2) << options[1];
        EXPECT_EQ(r.err.rfind("steadyturn: error: " + message, 0), 0u) << r.err;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_EQ(read_text(output), "an earlier map\n");
    }
}

// The published FNV-1a 64 test vectors (Fowler, Noll, Vo: "FNV test suite").
TEST(FileHash, Fnv1a64MatchesPublishedVectors) {
    EXPECT_EQ(io::fnv1a64(""), 0xcbf29ce484222325ULL);
    EXPECT_EQ(io::fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(io::fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

}  // namespace
}  // namespace steadyturn
