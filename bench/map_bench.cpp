// steadyturn_bench, in-process figures (issue 12, issue 8; docs/map.md): the
// solver alone, no CSV. Whole-process figures (start, load, solve, write the
// CSV, exit) are bench/end_to_end.py's.
//
//  - BM_RollSteerMap: issue 12's 200 × 200 map of the default bike,
//    `--roll 5:54.75:0.25 --steer 0.5:6.71875:0.03125`, with Newton and
//    with the fixed-point scheme, on 1 and 2 threads;
//  - BM_HardGrid: `--roll 5:60:0.25 --steer -2:8:0.05` (221 × 201), where
//    points beyond grip and beyond the arc's start have no turn; its
//    cpu_us_per_point against BM_RollSteerMap's is issue 12's ratio (≤ 2);
//  - BM_RollSpeedMap: a 200 × 200 roll × speed map (roll 5–55°,
//    20–250 km/h, the range of track data);
//  - BM_Trims: trims/s in-process over 40km/h@30m, 60km/h@40m, 30km/h@120m;
//    BM_UnreachableTrim: the time of 75km/h@30m (no trim: tyre saturation);
//  - BM_MachineClock: the machine's state while the figures above were
//    taken, for reading them: a dependent chain of x ← 1/(x + 1), no memory,
//    in CPU seconds per step. On the VM of docs/map.md the core's speed
//    changed by 1.4× within one day, and the maps' CPU figures with it:
//    CPU time does not remove that, this counter shows it.
//
// Map counters (the map runs its own threads, so the timings are taken here):
//   solved_per_s           solved points per second of wall-clock time
//   solved_per_s_per_core  the same per worker thread
//   solved_per_cpu_s       solved points per second of process CPU time,
//                          all threads together: the per-core rate, and
//                          less disturbed than the wall clock when other
//                          programs share the machine
//   cpu_us_per_point       process CPU time per grid point (solved or not)
//   evals_per_point        residual evaluations per grid point (MODEL.md §6)
//   solved                 solved points in the map (the same for every run
//                          of one method; compare across methods)
// Run from anywhere: the bike file is found through STEADYTURN_SOURCE_DIR.

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "io/units.hpp"
#include "io/vehicle_loader.hpp"
#include "solver/map_solver.hpp"
#include "solver/trim.hpp"

namespace {

using namespace steadyturn;

// start, start + step, ... (count values), in degrees, as radians: the grid
// `--roll start:end:step` of the command line.
std::vector<double> grid_rad(double start_deg, double step_deg, int count) {
    std::vector<double> values(count);
    for (int k = 0; k < count; ++k) values[k] = io::deg_to_rad(start_deg + step_deg * k);
    return values;
}

const vehicle::Vehicle& default_bike() {
    static const io::LoadedVehicle loaded =
        io::load_vehicle_file(std::string(STEADYTURN_SOURCE_DIR) + "/params/sport-touring-650.yaml");
    return loaded.vehicle;
}

double process_cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Solves `grid` once per benchmark iteration and sets the counters above.
void measure_maps(benchmark::State& state, const solver::MapGrid& grid, const solver::MapOptions& options,
                  const char* label) {
    const vehicle::Vehicle& bike = default_bike();
    double seconds = 0.0, cpu_seconds = 0.0, solved = 0.0, evaluations = 0.0, points = 0.0;
    for (auto _ : state) {
        const auto start = std::chrono::steady_clock::now();
        const double cpu_start = process_cpu_seconds();
        const std::vector<solver::PointResult> map = solver::solve_map(bike, grid, options);
        cpu_seconds += process_cpu_seconds() - cpu_start;
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        for (const solver::PointResult& p : map) {
            solved += p.status == solver::PointStatus::solved;
            evaluations += p.residual_evaluations;
        }
        points += static_cast<double>(map.size());
        benchmark::DoNotOptimize(map.data());
    }
    state.counters["solved_per_s"] = solved / seconds;
    state.counters["solved_per_s_per_core"] = solved / seconds / options.threads;
    state.counters["solved_per_cpu_s"] = solved / cpu_seconds;
    state.counters["cpu_us_per_point"] = 1e6 * cpu_seconds / points;
    state.counters["evals_per_point"] = evaluations / points;
    state.counters["solved"] = solved / static_cast<double>(state.iterations());
    state.SetLabel(label);
}

// Issue 12's grid: 200 × 200 over roll 5–54.75°, steer 0.5–6.71875°.
constexpr int kGridCount = 200;
constexpr double kRollStart_deg = 5.0, kRollStep_deg = 0.25;
constexpr double kSteerStart_deg = 0.5, kSteerStep_deg = 0.03125;

void BM_RollSteerMap(benchmark::State& state) {
    solver::MapGrid grid = solver::MapGrid::roll_by_steer(grid_rad(kRollStart_deg, kRollStep_deg, kGridCount),
                                                          grid_rad(kSteerStart_deg, kSteerStep_deg, kGridCount));
    solver::MapOptions options;
    options.point.method = static_cast<solver::SolveMethod>(state.range(0));
    options.threads = static_cast<unsigned>(state.range(1));
    measure_maps(state, grid, options, options.point.method == solver::SolveMethod::newton ? "newton" : "fixed-point");
}

// Issue 12's hard grid: roll 5:60:0.25 (221 values) × steer −2:8:0.05 (201).
constexpr int kHardRollCount = 221, kHardSteerCount = 201;
constexpr double kHardSteerStart_deg = -2.0, kHardSteerStep_deg = 0.05;

void BM_HardGrid(benchmark::State& state) {
    solver::MapGrid grid =
        solver::MapGrid::roll_by_steer(grid_rad(kRollStart_deg, kRollStep_deg, kHardRollCount),
                                       grid_rad(kHardSteerStart_deg, kHardSteerStep_deg, kHardSteerCount));
    solver::MapOptions options;
    options.threads = 1;
    measure_maps(state, grid, options, "hard grid, newton");
}

// The roll × speed grid: 200 × 200 points over roll 5–55° and 20–250 km/h.
constexpr double kSpeedRollEnd_deg = 55.0;
constexpr double kSpeedStart_kmh = 20.0, kSpeedEnd_kmh = 250.0;
constexpr double kKmhPerMps = 3.6;

void BM_RollSpeedMap(benchmark::State& state) {
    solver::MapGrid grid;
    grid.axis = solver::MapAxis::speed;
    grid.roll_rad = grid_rad(kRollStart_deg, (kSpeedRollEnd_deg - kRollStart_deg) / (kGridCount - 1), kGridCount);
    for (int k = 0; k < kGridCount; ++k) {
        grid.speed_mps.push_back((kSpeedStart_kmh + (kSpeedEnd_kmh - kSpeedStart_kmh) * k / (kGridCount - 1)) /
                                 kKmhPerMps);
    }
    solver::MapOptions options;
    options.threads = static_cast<unsigned>(state.range(0));
    measure_maps(state, grid, options, "roll x speed, newton");
}

solver::TrimTarget speed_radius(double speed_kmh, double radius_m) {
    solver::TrimTarget t;
    t.speed_mps = speed_kmh / kKmhPerMps;
    t.radius_m = radius_m;
    return t;
}

// Trims per CPU second over issue 12's three reachable targets; `trimmed`
// counts those trimmed per round (3 when all are).
void BM_Trims(benchmark::State& state) {
    const vehicle::Vehicle& bike = default_bike();
    const solver::TrimTarget targets[] = {speed_radius(40.0, 30.0), speed_radius(60.0, 40.0),
                                          speed_radius(30.0, 120.0)};
    double cpu = 0.0, trims = 0.0, trimmed = 0.0, solves = 0.0;
    for (auto _ : state) {
        const double start = process_cpu_seconds();
        for (const solver::TrimTarget& t : targets) {
            const solver::TrimResult r = solver::trim(bike, t);
            trimmed += r.status == solver::TrimStatus::trimmed;
            solves += r.point_solves;
            benchmark::DoNotOptimize(r.point.speed_mps);
        }
        cpu += process_cpu_seconds() - start;
        trims += std::size(targets);
    }
    state.counters["trims_per_cpu_s"] = trims / cpu;
    state.counters["trimmed_per_round"] = trimmed / static_cast<double>(state.iterations());
    state.counters["point_solves_per_trim"] = solves / trims;
}

// The unreachable target 75km/h@30m (1.5 g): its answer's CPU time (target
// ≤ 5 ms) and whether it is no_trim.
void BM_UnreachableTrim(benchmark::State& state) {
    const vehicle::Vehicle& bike = default_bike();
    double cpu = 0.0, no_trim = 0.0;
    for (auto _ : state) {
        const double start = process_cpu_seconds();
        const solver::TrimResult r = solver::trim(bike, speed_radius(75.0, 30.0));
        cpu += process_cpu_seconds() - start;
        no_trim += r.status == solver::TrimStatus::no_trim;
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["cpu_ms"] = 1e3 * cpu / n;
    state.counters["no_trim"] = no_trim / n;
}

void BM_MachineClock(benchmark::State& state) {
    constexpr int kSteps = 1 << 20;
    double x = 1.0;
    for (auto _ : state) {
        // Latency-bound: each step waits for the one before (x tends to
        // 1/golden ratio, never subnormal).
        for (int i = 0; i < kSteps; ++i) x = 1.0 / (x + 1.0);
        benchmark::DoNotOptimize(x);
    }
    state.counters["cpu_s_per_step"] =
        benchmark::Counter(kSteps, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// One map takes seconds, so a few whole maps per case are enough.
constexpr int kMapsPerCase = 3;

BENCHMARK(BM_RollSteerMap)
    ->ArgNames({"method", "threads"})
    ->Args({static_cast<int>(solver::SolveMethod::newton), 1})
    ->Args({static_cast<int>(solver::SolveMethod::newton), 2})
    ->Args({static_cast<int>(solver::SolveMethod::fixed_point), 1})
    ->Args({static_cast<int>(solver::SolveMethod::fixed_point), 2})
    ->Iterations(kMapsPerCase)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_HardGrid)->Iterations(kMapsPerCase)->UseRealTime()->Unit(benchmark::kMillisecond);

BENCHMARK(BM_RollSpeedMap)
    ->ArgNames({"threads"})
    ->Arg(1)
    ->Arg(2)
    ->Iterations(kMapsPerCase)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_Trims)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_UnreachableTrim)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MachineClock)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
