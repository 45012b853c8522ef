// The bad-input corpus of issue 12 ("Hardening"), end to end through the
// binary: each case gets one error line naming the option, file, key or line
// and exit status 2, or its valid result; nothing already there is lost.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "support/files.hpp"
#include "support/run_command.hpp"
#include "support/temp_dir.hpp"

extern char** environ;

namespace steadyturn {
namespace {

using test::run_command;
namespace fs = std::filesystem;

const std::string kFrontTyre = test::source_path("tyres/sharp2004-120-70-front.yaml");
const std::string kBike = test::source_path("params/sport-touring-650.yaml");

// Exit 2 and exactly one line on stderr that holds every one of `parts`.
void expect_one_error_line(const test::CommandResult& r, const std::vector<std::string>& parts) {
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("steadyturn: error: ", 0), 0u) << r.err;
    for (const std::string& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << "no '" << p << "' in " << r.err;
}

test::CommandResult steadyturn(std::vector<std::string> args) {
    args.insert(args.begin(), STEADYTURN_BINARY);
    return run_command(args);
}

// A shipped file with one line edited, written into `dir`.
std::string edited(const test::TempDir& dir, const std::string& source, const std::string& name,
                   const std::string& from, const std::string& to) {
    std::string text = test::read_text(source);
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("no '" + from + "' in " + source);
    text.replace(at, from.size(), to);
    return dir.write(name, text);
}

// ------------------------------------------------------------------ angles

TEST(BadInputAngles, RollOrSteerOutsideMinus90To90IsRefusedNamingTheOption) {
    expect_one_error_line(steadyturn({"point", "--roll", "180", "--steer", "3"}), {"--roll", "(-90, 90)", "180"});
    expect_one_error_line(steadyturn({"point", "--roll", "395", "--steer", "3"}), {"--roll", "395"});
    expect_one_error_line(steadyturn({"point", "--roll", "35", "--steer", "400"}), {"--steer", "400"});
    expect_one_error_line(steadyturn({"point", "--roll", "-90", "--steer", "3"}), {"--roll"});
    expect_one_error_line(steadyturn({"map", "--roll", "5:95:5", "--steer", "1:2:1"}), {"--roll", "95"});
    expect_one_error_line(steadyturn({"map", "--roll", "5:10:5", "--steer", "-100:2:1"}), {"--steer", "-100"});
    expect_one_error_line(steadyturn({"trim", "--speed", "40km/h", "--roll", "95deg"}), {"--roll", "95"});
    expect_one_error_line(steadyturn({"stability", "--roll", "180", "--steer", "3"}), {"--roll", "180"});
    expect_one_error_line(steadyturn({"tyre", kFrontTyre, "--load", "1000", "--camber", "1e308", "--slip", "0"}),
                          {"--camber", "1e308"});
    expect_one_error_line(steadyturn({"tyre", kFrontTyre, "--load", "1000", "--camber", "0", "--slip", "90"}),
                          {"--slip", "90"});
}

TEST(BadInputAngles, EightyNineAndSixtyDegreesStayValid) {
    // The bounds are open at ±90° only: 89° roll is solved (or classified),
    // 60° too, with exit status 0.
    for (const char* roll : {"89", "60", "-89"}) {
        const auto r = steadyturn({"point", "--roll", roll, "--steer", "3", "--format", "csv"});
        EXPECT_EQ(r.exit_code, 0) << roll << ": " << r.err;
        EXPECT_NE(r.out.find(std::string(",").append(roll).append(",3,")), std::string::npos) << r.out;
    }
    EXPECT_EQ(steadyturn({"point", "--roll", "35", "--steer", "60", "--format", "csv"}).exit_code, 0);
}

// ------------------------------------------------------------------ -o

TEST(BadInputOutput, ACharacterDeviceIsRefusedAndLeftADevice) {
    const auto r = steadyturn({"point", "--roll", "35", "--steer", "3", "-o", "/dev/full"});
    expect_one_error_line(r, {"'/dev/full'", "a device, not a regular file"});
    struct stat st {};
    ASSERT_EQ(::stat("/dev/full", &st), 0);
    EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(BadInputOutput, AReadOnlyFileIsRefusedAndKeptAsItWas) {
    const test::TempDir dir;
    const std::string path = dir.write("old.csv", "old\n");
    fs::permissions(path, fs::perms::owner_read | fs::perms::group_read);
    expect_one_error_line(steadyturn({"point", "--roll", "35", "--steer", "3", "-o", path}), {path, "read-only"});
    EXPECT_EQ(test::read_text(path), "old\n");
    EXPECT_EQ(fs::status(path).permissions(), fs::perms::owner_read | fs::perms::group_read);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), {}), 1);
}

TEST(BadInputOutput, ADirectoryIsRefused) {
    const test::TempDir dir;
    expect_one_error_line(steadyturn({"point", "--roll", "35", "--steer", "3", "-o", dir.path().string()}),
                          {"a directory, not a regular file"});
}

TEST(BadInputOutput, AReplacedFileKeepsItsPermissions) {
    const test::TempDir dir;
    const std::string path = dir.write("out.csv", "old\n");
    const fs::perms mode = fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read;
    fs::permissions(path, mode);
    ASSERT_EQ(steadyturn({"point", "--roll", "35", "--steer", "3", "-o", path}).exit_code, 0);
    EXPECT_NE(test::read_text(path), "old\n");
    EXPECT_EQ(fs::status(path).permissions(), mode);
}

TEST(BadInputOutput, SigtermDuringTheWriteRemovesTheTemporaryFile) {
    const test::TempDir dir;
    const std::string target = dir.file("curves.csv");
    // 1e6 rows (the limit): long enough to be caught while writing.
    const std::vector<std::string> args{STEADYTURN_BINARY, "tyre",     kFrontTyre,  "--load",  "100:1090:10",
                                        "--camber",        "0:49:1",   "--slip",    "-10:9.9:0.1", "-o", target};
    std::vector<char*> argv;
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    pid_t pid = 0;
    ASSERT_EQ(::posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ), 0);
    // Wait (up to 60 s) for the temporary file to appear beside the target.
    bool seen = false;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!seen && std::chrono::steady_clock::now() < deadline) {
        for (const auto& e : fs::directory_iterator(dir.path())) seen = seen || e.path().string().find(".tmp") != std::string::npos;
        if (!seen) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    ASSERT_TRUE(seen) << "the run ended, or never wrote, before it could be interrupted";
    ::kill(pid, SIGTERM);
    int status = 0;
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    ASSERT_TRUE(WIFSIGNALED(status)) << "it finished before the signal arrived";
    EXPECT_EQ(WTERMSIG(status), SIGTERM);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), {}), 0) << "a file was left behind";
}

// ------------------------------------------------------------------ tyre

TEST(BadInputTyre, LoadsOutsideTheFormulasRangeAreRefusedNamingTheLoadAndFz0) {
    // tyre/magic_formula_domain.hpp: 1e-6 to 10 times Fz0_N (1100 N here).
    for (const char* load : {"1e308", "5e-324", "11001"}) {
        expect_one_error_line(steadyturn({"tyre", kFrontTyre, "--load", load, "--camber", "0", "--slip", "1"}),
                              {"--load", "Fz0_N = 1100"});
    }
    EXPECT_EQ(steadyturn({"tyre", kFrontTyre, "--load", "11000", "--camber", "0", "--slip", "1"}).exit_code, 0);
}

TEST(BadInputTyre, EquationThreeAndEightOutsideTheirDomainAreRefused) {
    const test::TempDir dir;
    // pDx1 = 1.381 with pDx2 = -1.381 makes D_x = 0 at dfz = 1 (2200 N).
    const std::string dx = edited(dir, kFrontTyre, "dx.yaml", "pDx2: -0.04143", "pDx2: -1.381");
    expect_one_error_line(steadyturn({"tyre", dx, "--load", "2200", "--camber", "0", "--slip", "1"}),
                          {"--load 2200", "eq. (3)", "pDx2 = -1.381"});
    // pDy3 = -1: 1 + pDy3 γ² = 0 at γ = 1 rad.
    const std::string dy = edited(dir, kFrontTyre, "dy.yaml", "pDy3: 0", "pDy3: -1");
    expect_one_error_line(steadyturn({"tyre", dy, "--load", "1000", "--camber", "57.29577951308232", "--slip", "1"}),
                          {"--camber 57.29577951308232", "eq. (8)"});
    const auto inside = steadyturn({"tyre", dy, "--load", "1000", "--camber", "0:57:1", "--slip", "1"});
    EXPECT_EQ(inside.exit_code, 0) << inside.err;
    EXPECT_EQ(inside.out.find("nan"), std::string::npos);
    EXPECT_EQ(inside.out.find("inf"), std::string::npos);
}

TEST(BadInputTyre, TinyScalingFactorsAndATinyNominalLoadAreRefused) {
    const test::TempDir dir;
    for (const char* factor : {"LMUX", "LMUY"}) {
        const std::string file =
            edited(dir, kFrontTyre, std::string(factor) + ".yaml", std::string(factor) + ": 1", std::string(factor) + ": 5e-324");
        expect_one_error_line(steadyturn({"tyre", file, "--load", "1000", "--camber", "0", "--slip", "1"}),
                              {file + ":", "magic_formula.scaling." + std::string(factor), "[0.001, 1000]"});
    }
    const std::string fz0 = edited(dir, kFrontTyre, "fz0.yaml", "Fz0_N: 1100", "Fz0_N: 1");
    expect_one_error_line(steadyturn({"tyre", fz0, "--load", "1000", "--camber", "0", "--slip", "1"}),
                          {"--load 1000", "Fz0_N = 1"});
}

// ------------------------------------------------------------------ quoting

TEST(BadInputQuoting, AHugeValueGivesAShortLine) {
    // 100 kB: below Linux's 128 kB limit on one argument (MAX_ARG_STRLEN).
    const std::string huge(100'000, '7');
    const auto r = steadyturn({"point", "--roll", huge + "x", "--steer", "3"});
    expect_one_error_line(r, {"--roll", "(100001 bytes)"});
    EXPECT_LT(r.err.size(), 1200u);
}

TEST(BadInputQuoting, RawBytesAreEscaped) {
    const auto r = steadyturn({"point", "--roll", "3\x01\xff", "--steer", "3"});
    expect_one_error_line(r, {"--roll '3\\x01\\xff'"});
}

TEST(BadInputQuoting, AHugeLogLineGivesAShortLine) {
    const test::TempDir dir;
    const std::string log = dir.write("lap.csv", "time,speed,roll,steer\n0," + std::string(1'000'000, 'z') + ",30,2\n");
    const auto r = steadyturn({"compare", "--log", log});
    expect_one_error_line(r, {log + ":2:", "column 'speed' (2)", "(1000000 bytes)"});
    EXPECT_LT(r.err.size(), 1200u);
}

// ------------------------------------------------------------------ YAML

TEST(BadInputYaml, ManyUnknownKeysGiveOneShortLine) {
    // Fifty thousand keys: a quadratic reader took seconds here (issue 12).
    const test::TempDir dir;
    std::string text = test::read_text(kBike);
    for (int k = 0; k < 50'000; ++k) text += "zz" + std::to_string(k) + ": 1\n";
    const std::string bike = dir.write("bike.yaml", text);
    const auto r = steadyturn({"point", "--bike", bike, "--roll", "30", "--steer", "2"});
    expect_one_error_line(r, {"unknown key 'zz0'", "and 49989 more"});
    EXPECT_LT(r.err.size(), 400u);
}

TEST(BadInputYaml, NonUtf8BytesAreRefusedWithTheirLine) {
    const test::TempDir dir;
    const std::string file = edited(dir, kFrontTyre, "latin1.yaml", "name:", "# caf\xe9\nname:");
    const int line = test::line_number_of(test::read_text(file), "# caf");
    expect_one_error_line(steadyturn({"tyre", file, "--load", "1000", "--camber", "0", "--slip", "1"}),
                          {file + ":" + std::to_string(line) + ": not UTF-8 text: byte \\xe9"});
}

// ------------------------------------------------------------------ limits

TEST(BadInputLimits, ProductsAreCheckedBeforeAnyWork) {
    expect_one_error_line(
        steadyturn({"sweep", "--set", "front.LKYC=0.5:1.5:1e-5", "--set", "rear.LKYC=0.9,1.1", "--trim", "40km/h@30m"}),
        {"--set x --trim", "100001 x 2 x 1 = 200002 trims", "limit of 100000"});
    const test::TempDir dir;
    expect_one_error_line(steadyturn({"sweep", "--map", "--roll", "5:50:0.001", "--steer", "1:6:0.001", "-o",
                                      dir.path().string()}),
                          {"--roll x --steer", "45001 x 5001", "limit of 100000000"});
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), {}), 0);
    expect_one_error_line(steadyturn({"tyre", kFrontTyre, "--load", "1:2000:1", "--camber", "0:50:1", "--slip",
                                      "-10:10:0.1"}),
                          {"--load x --camber x --slip x --kappa", "2000 x 51 x 201 x 1", "limit of 1000000"});
}

TEST(BadInputLimits, ThreadsBeyondTheRowsAreCutWithANote) {
    const auto r = steadyturn({"map", "--roll", "30:31:1", "--steer", "2:3:1", "--threads", "100000"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "steadyturn: note: --threads 100000: using 2 (at most one per --roll value, 2 here, and at most 256)\n");
    EXPECT_NE(r.out.find("solved,"), std::string::npos);
}

// ------------------------------------------------------------------ compare, fit

std::string steady_log() {
    std::string s = "time,speed,roll,steer,radius\n";
    for (int k = 0; k <= 60; ++k) s += std::to_string(0.05 * k) + ",42.5,34.36,3.02,20\n";
    return s;
}

TEST(BadInputOutputs, CompareRefusesToWriteOverItsLog) {
    const test::TempDir dir;
    const std::string log = dir.write("lap.csv", steady_log());
    expect_one_error_line(steadyturn({"compare", "--log", log, "-o", log}), {"-o '" + log + "'", "--log"});
    EXPECT_EQ(test::read_text(log), steady_log());
}

TEST(BadInputOutputs, FitWritesNothingWhenAnOutputCannotBeWritten) {
    const test::TempDir dir;
    const std::string log = dir.write("lap.csv", steady_log());
    const std::string report = dir.file("report.csv");
    // --write below a regular file: refused before the fit runs, and the
    // report (-o) is not written either.
    const std::string blocker = dir.write("blocker", "x");
    expect_one_error_line(steadyturn({"fit", "--log", log, "--free", "front.LKYC", "-o", report, "--write",
                                      blocker + "/fitted"}),
                          {"--write", "is not a directory"});
    EXPECT_FALSE(fs::exists(report));
    // A read-only report: refused before the fit, no --write directory made.
    const std::string readonly = dir.write("readonly.csv", "keep\n");
    fs::permissions(readonly, fs::perms::owner_read);
    expect_one_error_line(steadyturn({"fit", "--log", log, "--free", "front.LKYC", "-o", readonly, "--write",
                                      dir.file("fitted")}),
                          {readonly, "read-only"});
    EXPECT_FALSE(fs::exists(dir.file("fitted")));
    EXPECT_EQ(test::read_text(readonly), "keep\n");
}

// ------------------------------------------------------------------ logs

TEST(BadInputLogs, NegativeOrOverflowingSpeedsNameFileLineAndColumn) {
    const test::TempDir dir;
    for (const char* speed : {"-5", "1e300"}) {
        std::string text = steady_log();
        text += "3.1," + std::string(speed) + ",34.36,3.02,20\n";
        const std::string log = dir.write("lap.csv", text);
        expect_one_error_line(steadyturn({"compare", "--log", log}),
                              {log + ":63:", "column 'speed' (2)", std::string("'").append(speed).append("'"), "[0, 500] m/s"});
    }
}

// ------------------------------------------------------------------ minor

TEST(BadInputMinor, AMissingTyreFileNamesTheBikeKey) {
    const test::TempDir dir;
    std::string text = test::read_text(kBike);
    const std::string from = "../tyres/sharp2004-180-55-rear.yaml";
    text.replace(text.find(from), from.size(), "absent.yaml");
    fs::create_directory(dir.file("params"));
    const std::string bike = dir.write("params/bike.yaml", text);
    const int line = test::line_number_of(text, "  rear:");
    expect_one_error_line(steadyturn({"point", "--bike", bike, "--roll", "30", "--steer", "2"}),
                          {bike + ":" + std::to_string(line) + ": tyres.rear: '", "absent.yaml': no such file"});
    expect_one_error_line(steadyturn({"point", "--rear", dir.path().string(), "--roll", "30", "--steer", "2"}),
                          {"--rear '", "is a directory"});
}

TEST(BadInputMinor, AnUnknownCommandIsNamed) {
    expect_one_error_line(steadyturn({"bogus"}), {"unknown command 'bogus'", "point", "map"});
    expect_one_error_line(steadyturn({"point", "--steer", "3"}), {"--roll is required"});
}

TEST(BadInputMinor, SetSuggestionsNameOnlyPathsThatExist) {
    // The benchmark bicycle gives its bodies whole, not as parts: no
    // suggestion may name a part, and each one must be found by --set.
    const std::string bicycle = test::source_path("params/benchmark-bicycle.yaml");
    const auto r = steadyturn({"sweep", "--bike", bicycle, "--set", "bike.geometry.foo_m=1", "--trim", "20km/h@30m"});
    expect_one_error_line(r, {"unknown motorcycle parameter 'geometry.foo_m'", "such as geometry."});
    EXPECT_EQ(r.err.find("parts"), std::string::npos) << r.err;
    const std::size_t such = r.err.find("such as ") + 8;
    const std::string first = r.err.substr(such, r.err.find_first_of(",) ", such) - such);
    const auto set = steadyturn({"sweep", "--bike", bicycle, "--set", "bike." + first + "=1", "--trim", "20km/h@30m"});
    EXPECT_EQ(set.err.find("unknown motorcycle parameter"), std::string::npos) << first << ": " << set.err;
}

}  // namespace
}  // namespace steadyturn
