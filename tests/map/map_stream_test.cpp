// Streamed maps (io/map_stream.hpp, docs/map.md "Streaming"): the bytes of
// the whole map written after the solve, for any thread count and either
// kind of map; an error part-way through leaves an earlier output file as it
// was, no temporary file behind, and names the first failing point in grid
// order, the same on any number of threads; the limits of a streamed map.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "io/map_csv.hpp"
#include "io/map_stream.hpp"
#include "io/units.hpp"
#include "solver/map_solver.hpp"
#include "support/files.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"
#include "support/tir_files.hpp"

namespace steadyturn {
namespace {

constexpr const char* kBike = "params/sport-touring-650.yaml";

std::string streamed(const io::LoadedVehicle& loaded, const solver::MapGrid& grid, unsigned threads,
                     const io::MapProvenance& provenance) {
    solver::MapOptions options;
    options.threads = threads;
    std::ostringstream out;
    io::write_map_stream(out, loaded, grid, options, {provenance, io::kDefaultSignificantDigits, {}});
    return out.str();
}

// Roll × speed (the target speed cell of each row's points) and roll ×
// steer with unsolved points (negative steer at 40°): the stream on 1 and 3
// threads gives the bytes of write_map_csv over solve_map's whole vector.
TEST(MapStream, BytesOfTheWholeMapOnAnyThreads) {
    const io::LoadedVehicle loaded = io::load_vehicle_file(test::source_path(kBike));
    const io::MapProvenance provenance{"in-process", io::vehicle_input_files(loaded)};
    solver::MapGrid speed;
    speed.axis = solver::MapAxis::speed;
    speed.roll_rad = {io::deg_to_rad(50.0), io::deg_to_rad(55.0), io::deg_to_rad(58.0)};
    speed.speed_mps = {20.0 / io::kKmhPerMps, 80.0 / io::kKmhPerMps, 150.0 / io::kKmhPerMps};
    solver::MapGrid steer;
    for (double roll = 5.0; roll <= 40.0; roll += 17.5) steer.roll_rad.push_back(io::deg_to_rad(roll));
    for (double delta = -1.0; delta <= 6.0; delta += 1.75) steer.steer_rad.push_back(io::deg_to_rad(delta));
    for (const solver::MapGrid& grid : {speed, steer}) {
        std::ostringstream whole;
        io::write_map_csv(whole, provenance, solver::solve_map(loaded.vehicle, grid), {},
                          grid.axis == solver::MapAxis::speed ? grid.speed_mps : std::vector<double>{});
        EXPECT_TRUE(streamed(loaded, grid, 1, provenance) == whole.str());
        EXPECT_TRUE(streamed(loaded, grid, 3, provenance) == whole.str());
    }
}

// A front .tir in `validity: error` mode: the 5° row's cambers are within
// its ±0.175 rad, the 15° row's are not, so the map fails part-way, after
// the first rows went to the temporary file.
TEST(MapStream, AnErrorPartWayKeepsTheEarlierFileAndNamesTheFirstPoint) {
    const test::TempDir dir;
    const std::string strict =
        test::write_tir_wrapper(dir, "strict.yaml", test::kBookTir, 0.06, "tir:\n  validity: error\n");
    const std::string output = dir.write("map.csv", "an earlier map\n");
    std::string first_error;
    for (const char* threads : {"1", "2", "3"}) {
        const auto r = test::run_command({STEADYTURN_BINARY, "map", "--bike", test::source_path(kBike), "--front",
                                          strict, "--roll", "5:40:5", "--steer", "1:4:1", "--threads", threads, "-o",
                                          output});
        EXPECT_EQ(r.exit_code, 2) << threads;
        EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
        EXPECT_NE(r.err.find("(validity: error"), std::string::npos) << r.err;
        if (first_error.empty()) first_error = r.err;
        EXPECT_EQ(r.err, first_error) << "the error depends on the thread count";
        EXPECT_EQ(test::read_text(output), "an earlier map\n");
        std::size_t files = 0;
        for (const auto& entry : std::filesystem::directory_iterator(dir.path())) files += entry.is_regular_file();
        EXPECT_EQ(files, 2u) << "a temporary file was left behind";  // strict.yaml and map.csv
    }
}

TEST(MapStream, LimitsOfAStreamedMap) {
    const test::TempDir dir;
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        // 17801 × 17801 = 3.2e8 > 10⁸, each axis and row within its own limit.
        {{"--roll", "-89:89:0.01", "--steer", "-89:89:0.01"},
         "--roll x --steer: 17801 x 17801 = 316875601 points, more than the limit of 100000000"},
        {{"--roll", "5:6:1", "--steer", "0:80:0.0005"},
         "--steer: 160001 values (the points of one roll, held together), more than the limit of 100000"},
    };
    for (const auto& [options, message] : cases) {
        std::vector<std::string> argv{STEADYTURN_BINARY, "map", "-o", dir.file("map.csv")};
        argv.insert(argv.end(), options.begin(), options.end());
        const auto r = test::run_command(argv);
        EXPECT_EQ(r.exit_code, 2);
        EXPECT_EQ(r.err, "steadyturn: error: " + message + "\n");
        EXPECT_FALSE(std::filesystem::exists(dir.file("map.csv")));
    }
}

}  // namespace
}  // namespace steadyturn
