// `steadyturn tyre` end to end: run the built binary on the shipped front
// tyre, check the CSV against the library, the error path (exit status 2, one
// line on stderr, no output file), and plots/plot_tyre.py on the CSV.

#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "io/number_text.hpp"
#include "io/units.hpp"
#include "support/files.hpp"
#include "support/run_command.hpp"
#include "support/shipped_tyres.hpp"
#include "support/temp_dir.hpp"
#include "tyre/magic_formula.hpp"

namespace steadyturn::test {
namespace {

constexpr int kExitBadInput = 2;
const char* const kHeader = "load_N,camber_deg,slip_deg,kappa,Fx_N,Fy_N,Mz_Nm,Fy_over_Fz";

std::vector<std::string> split_lines(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

std::vector<double> parse_row(const std::string& line) {
    std::vector<double> values;
    std::istringstream in(line);
    for (std::string cell; std::getline(in, cell, ',');) values.push_back(io::parse_number(cell).value());
    return values;
}

CommandResult run_tyre(const std::vector<std::string>& args) {
    std::vector<std::string> argv = {STEADYTURN_BINARY, "tyre", source_path(kFrontTyreFile)};
    argv.insert(argv.end(), args.begin(), args.end());
    return run_command(argv);
}

TEST(TyreCommand, WritesTheLibraryForcesAsCsv) {
    const TempDir dir;
    const std::string csv = dir.file("front.csv");
    const CommandResult r = run_tyre({"--load", "1100", "--camber", "0:10:5", "--slip", "-1,0,1", "-o", csv});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "");
    const std::vector<std::string> lines = split_lines(read_text(csv));
    ASSERT_EQ(lines.size(), 1u + 3u * 3u);  // header, 3 cambers × 3 slips
    EXPECT_EQ(lines[0], kHeader);

    // Row "1100,5,1,...": camber 5°, slip 1°. Numbers round-trip, so the
    // values equal the library's exactly.
    const std::vector<double> row = parse_row(lines[1 + 3 + 2]);
    ASSERT_EQ(row.size(), 8u);
    EXPECT_EQ(row[0], 1100.0);
    EXPECT_EQ(row[1], 5.0);
    EXPECT_EQ(row[2], 1.0);
    const tyre::MagicFormulaParams p = load_shipped_tyre(kFrontTyreFile).magic;
    const tyre::TyreForces<double> f = tyre::magic_formula(p, io::deg_to_rad(1.0), io::deg_to_rad(5.0), 1100.0, 0.0);
    EXPECT_EQ(row[4], f.Fx_N);
    EXPECT_EQ(row[5], f.Fy_N);
    EXPECT_EQ(row[6], f.Mz_Nm);
    EXPECT_EQ(row[7], f.Fy_N / 1100.0);

    // Without -o the same table goes to standard output.
    const CommandResult to_stdout = run_tyre({"--load", "1100", "--camber", "0:10:5", "--slip", "-1,0,1"});
    EXPECT_EQ(to_stdout.exit_code, 0);
    EXPECT_EQ(to_stdout.out, read_text(csv));
}

TEST(TyreCommand, BadRangeIsOneErrorLineAndExitStatus2) {
    const TempDir dir;
    const std::string csv = dir.file("never.csv");
    const CommandResult r = run_tyre({"--load", "1100", "--camber", "10:0:1", "--slip", "0", "-o", csv});
    EXPECT_EQ(r.exit_code, kExitBadInput);
    EXPECT_EQ(r.out, "");
    EXPECT_EQ(r.err, "steadyturn: error: --camber '10:0:1': end 0 is below start 10\n");
    EXPECT_FALSE(std::filesystem::exists(csv));
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));  // no temporary left behind

    const CommandResult zero_step = run_tyre({"--load", "1100", "--camber", "0:10:0", "--slip", "0"});
    EXPECT_EQ(zero_step.exit_code, kExitBadInput);
    EXPECT_EQ(zero_step.err, "steadyturn: error: --camber '0:10:0': step: expected a number > 0, got 0\n");

    const CommandResult bad_load = run_tyre({"--load", "-5", "--camber", "0", "--slip", "0"});
    EXPECT_EQ(bad_load.exit_code, kExitBadInput);
    EXPECT_EQ(bad_load.err, "steadyturn: error: --load '-5': value 1: expected a number > 0, got -5\n");
}

bool python_has_matplotlib() {
    return run_command({STEADYTURN_PYTHON, "-c", "import matplotlib"}).exit_code == 0;
}

TEST(PlotTyre, DrawsThePngFromTheCsv) {
    if (!python_has_matplotlib()) GTEST_SKIP() << STEADYTURN_PYTHON << " has no matplotlib";
    const TempDir dir;
    const std::string csv = dir.file("front.csv");
    const std::string png = dir.file("front.png");
    ASSERT_EQ(run_tyre({"--load", "1100", "--camber", "0:50:5", "--slip", "-1,-0.5,0,0.5,1", "-o", csv}).exit_code, 0);
    const CommandResult r = run_command({STEADYTURN_PYTHON, source_path("plots/plot_tyre.py"), csv, "-o", png});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const std::string image = read_text(png);
    ASSERT_GT(image.size(), 8u);
    EXPECT_EQ(image.substr(1, 3), "PNG");  // PNG signature: \x89 P N G
}

TEST(PlotTyre, BadCsvIsOneErrorLineAndExitStatus2) {
    if (!python_has_matplotlib()) GTEST_SKIP() << STEADYTURN_PYTHON << " has no matplotlib";
    const TempDir dir;
    const std::string csv = dir.write("bad.csv", "load_N,camber_deg\n1100,0\n");
    const CommandResult r =
        run_command({STEADYTURN_PYTHON, source_path("plots/plot_tyre.py"), csv, "-o", dir.file("x.png")});
    EXPECT_EQ(r.exit_code, kExitBadInput);
    EXPECT_EQ(r.err, "plot_tyre.py: error: " + csv + ": missing column(s) slip_deg, kappa, Fy_over_Fz\n");
    const CommandResult missing =
        run_command({STEADYTURN_PYTHON, source_path("plots/plot_tyre.py"), dir.file("absent.csv"), "-o", "x.png"});
    EXPECT_EQ(missing.exit_code, kExitBadInput);
    EXPECT_EQ(missing.err, "plot_tyre.py: error: " + dir.file("absent.csv") + ": No such file or directory\n");
}

}  // namespace
}  // namespace steadyturn::test
