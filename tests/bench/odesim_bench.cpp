// odesim_bench (scripts/bench): every method through odesim's one loop on both scenes, Boost.Odeint and a
// hand-written RK4 loop on the same cannon, the trajectory CSV writer next to bare fmt; then the ratios.
#include "ratio_table.hpp"
#include "references.hpp"

#include "analysis/comparison.hpp"
#include "core/integrate.hpp"
#include "core/observers.hpp"
#include "io/output_file.hpp"
#include "io/trajectory_csv.hpp"
#include "methods/registry.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <unistd.h>

namespace odesim::bench {

namespace {

/// Steps per timed run, for every integrator alike: 10 s at the default dt, through the ground for a
/// flight (the default shot lands after 148 steps and then falls at its terminal speed).
constexpr std::int64_t steps_per_run = 1000;
/// The CLI's default step for both scenes (--dt).
constexpr double dt_s = 0.01;
/// Rows are buffered and written in blocks of this size, as TrajectoryCsv does.
constexpr std::size_t flush_bytes = std::size_t{1} << 16;
/// A sink that discards what it is given; OutputFile writes a device in place.
constexpr const char* discard_path = "/dev/null";

/// Exactly steps_per_run steps, whatever the state: what `odesim timing` runs.
Horizon fixed_steps() {
    Horizon horizon;
    horizon.t_end_s = static_cast<double>(steps_per_run) * dt_s;
    horizon.max_steps = steps_per_run;
    horizon.divergence_limit = std::numeric_limits<double>::infinity();
    return horizon;
}

/// One trajectory row: the time and the state the CSV writer is handed.
struct Row {
    double t_s;
    Cannon::StateType state;
};

/// Observer that keeps every state: the rows the CSV benchmarks write.
struct Recorder {
    std::vector<Row>& rows;
    void operator()(std::int64_t /*n*/, double t_s, const Cannon::StateType& s) { rows.push_back({t_s, s}); }
    void finish(std::int64_t /*n*/, double /*t_s*/, const Cannon::StateType& /*s*/) {}
};

/// What every benchmark reads: the default scenes, the cannon as odeint sees it, and a real RK4 trajectory
/// (steps_per_run + 1 rows) for the CSV.
struct Fixture {
    Cannon cannon{CannonParams{}};
    Spring spring{SpringParams{}};
    CannonSystem system{CannonParams{}};
    std::vector<Row> rows;

    Fixture() {
        rows.reserve(steps_per_run + 1);
        Recorder recorder{rows};
        integrate<Rk4>(cannon, dt_s, fixed_steps(), NoEvent{}, recorder);
    }
};

/// Counters of a stepping benchmark: the units of work per iteration (steps, for the ratio table), the
/// derivative evaluations per step, and the real time per step (s, shown with its SI prefix).
void set_step_counters(benchmark::State& state, std::int64_t steps, double rhs_evals_per_step) {
    const auto n = static_cast<double>(steps);
    state.counters[units_counter] = n;
    state.counters["rhs_evals_per_step"] = rhs_evals_per_step;
    state.counters["time_per_step"] =
        benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void set_row_counters(benchmark::State& state, std::size_t rows) {
    const auto n = static_cast<double>(rows);
    state.counters[units_counter] = n;
    state.counters["rows_per_s"] = benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate);
    state.counters["time_per_row"] =
        benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// --- (a) odesim's loop -------------------------------------------------------------------------------------

/// integrate<M> with no observer and no event, steps_per_run steps. The loop checks every state for
/// divergence, so the whole state is computed even though nothing reads it but the Outcome.
template <Method M, Scene S>
void bm_integrate(benchmark::State& state, const S& scene) {
    const Horizon horizon = fixed_steps();
    Outcome out;
    for (auto _ : state) {
        NullObserver none;
        out = integrate<M>(scene, dt_s, horizon, NoEvent{}, none);
        benchmark::DoNotOptimize(out);
        benchmark::ClobberMemory();
    }
    if (out.steps != steps_per_run) {
        state.SkipWithError("the run did not take steps_per_run steps");
        return;
    }
    set_step_counters(state, out.steps, static_cast<double>(out.rhs_evals) / static_cast<double>(out.steps));
}

// --- (b), (c) the references -----------------------------------------------------------------------------

/// Counts derivative evaluations, for the counters (outside the timed loops).
struct CountingSystem {
    CannonSystem system;
    std::int64_t* evaluations;
    void operator()(const Array6& y, Array6& dydt, double t_s) const {
        ++*evaluations;
        system(y, dydt, t_s);
    }
};

template <class Driver>
double evaluations_per_step(const Fixture& f, Driver driver) {
    std::int64_t evaluations = 0;
    Array6 y = initial_array(f.cannon);
    driver(CountingSystem{f.system, &evaluations}, y, dt_s, steps_per_run);
    return static_cast<double>(evaluations) / static_cast<double>(steps_per_run);
}

/// One of the reference drivers on the cannon, from the same initial state, steps_per_run steps.
template <class Driver, class CountedDriver>
void bm_reference(benchmark::State& state, const Fixture& f, Driver driver, CountedDriver counted) {
    const Array6 y0 = initial_array(f.cannon);
    for (auto _ : state) {
        Array6 y = y0;
        driver(f.system, y, dt_s, steps_per_run);
        benchmark::DoNotOptimize(y);
        benchmark::ClobberMemory();
    }
    set_step_counters(state, steps_per_run, evaluations_per_step(f, counted));
}

// --- (d) trajectory CSV ------------------------------------------------------------------------------------

/// The real writer (every row kept, no exact columns) into /dev/null.
void bm_trajectory_csv(benchmark::State& state, const Fixture& f) {
    OutputFile out(discard_path);
    TrajectoryCsv<Cannon, Comparison<Cannon>> csv(out, 1, nullptr);
    std::int64_t n = 0;
    for (auto _ : state) {
        for (const Row& r : f.rows) {
            csv(n++, r.t_s, r.state);
        }
        benchmark::ClobberMemory();
    }
    csv.finish(n - 1, f.rows.back().t_s, f.rows.back().state);
    out.commit();
    set_row_counters(state, f.rows.size());
}

/// The same rows formatted by one fmt::format_to per row ("{}": shortest round-trip), into a buffer
/// written to the same kind of sink in blocks of flush_bytes.
void format_rows(const std::vector<Row>& rows, fmt::memory_buffer& buffer, OutputFile& out) {
    for (const Row& r : rows) {
        const Cannon::StateType& s = r.state;
        fmt::format_to(std::back_inserter(buffer), "{},{},{},{},{},{},{}\n", r.t_s, s.x(0), s.x(1), s.x(2),
                       s.v(0), s.v(1), s.v(2));
        if (buffer.size() >= flush_bytes) {
            out.write(buffer.data(), buffer.size());
            buffer.clear();
        }
    }
}

void bm_bare_fmt(benchmark::State& state, const Fixture& f) {
    OutputFile out(discard_path);
    fmt::memory_buffer buffer;
    for (auto _ : state) {
        format_rows(f.rows, buffer, out);
        benchmark::ClobberMemory();
    }
    out.write(buffer.data(), buffer.size());
    out.commit();
    set_row_counters(state, f.rows.size());
}

// --- the same work -----------------------------------------------------------------------------------------

/// Largest component difference relative to the largest component.
double relative_difference(const Cannon::StateType& ours, const Array6& theirs) {
    double scale = 0.0;
    double diff = 0.0;
    for (int i = 0; i < 3; ++i) {
        const auto j = static_cast<std::size_t>(i);
        scale = std::max({scale, std::abs(theirs[j]), std::abs(theirs[j + 3])});
        diff = std::max({diff, std::abs(ours.x(i) - theirs[j]), std::abs(ours.v(i) - theirs[j + 3])});
    }
    return diff / scale;
}

/// Before anything is timed: the variants compared by a ratio must do the same work. Our RK4 and Euler
/// must end where odeint's (and the hand loop) end after the same steps, to round-off, and the CSV writer
/// must write byte for byte the rows the bare fmt loop writes. Returns false, saying why, otherwise.
bool same_work(const Fixture& f) {
    bool ok = true;
    auto final_state = [&]<Method M>(M) {
        FinalState<Cannon::StateType> last;
        integrate<M>(f.cannon, dt_s, fixed_steps(), NoEvent{}, last);
        return last.state;
    };
    const Cannon::StateType ours_rk4 = final_state(Rk4{});
    const Cannon::StateType ours_euler = final_state(Euler{});
    auto check = [&](const char* what, const Cannon::StateType& ours, auto driver) {
        Array6 y = initial_array(f.cannon);
        driver(f.system, y, dt_s, steps_per_run);
        const double d = relative_difference(ours, y);
        if (!(d <= 1e-12)) {
            std::cerr << fmt::format(
                "odesim_bench: {} ends {:.3g} (relative) away from odesim's after {} steps\n", what, d,
                steps_per_run);
            ok = false;
        }
    };
    check("odeint runge_kutta4", ours_rk4, odeint_rk4<CannonSystem>);
    check("the hand-written RK4", ours_rk4, hand_rk4<CannonSystem>);
    check("odeint euler", ours_euler, odeint_euler<CannonSystem>);

    // The writer into a real file, read back without its header; the bare loop into memory.
    const std::filesystem::path path =
        std::filesystem::temp_directory_path() / fmt::format("odesim_bench_{}.csv", ::getpid());
    {
        OutputFile out(path.string());
        TrajectoryCsv<Cannon, Comparison<Cannon>> csv(out, 1, nullptr);
        for (std::size_t n = 0; n < f.rows.size(); ++n) {
            csv(static_cast<std::int64_t>(n), f.rows[n].t_s, f.rows[n].state);
        }
        csv.finish(static_cast<std::int64_t>(f.rows.size()) - 1, f.rows.back().t_s, f.rows.back().state);
        out.commit();
    }
    std::string written;
    {
        std::ifstream in(path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        written = text.str();
    }
    std::filesystem::remove(path);
    written.erase(0, written.find('\n') + 1);
    std::string bare;
    {
        const std::filesystem::path bare_path = path.string() + ".bare";
        {
            OutputFile out(bare_path.string());
            fmt::memory_buffer buffer;
            format_rows(f.rows, buffer, out);
            out.write(buffer.data(), buffer.size());
            out.commit();
        }
        std::ifstream in(bare_path, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        bare = text.str();
        std::filesystem::remove(bare_path);
    }
    if (written != bare || bare.empty()) {
        std::cerr << "odesim_bench: TrajectoryCsv and the bare fmt loop do not write the same rows\n";
        ok = false;
    }
    return ok;
}

// --- registration ------------------------------------------------------------------------------------------

/// Every benchmark runs and reports on real time, like the ratio table, so that its counters agree with it.
template <class F>
void add(const std::string& name, F&& run) {
    benchmark::RegisterBenchmark(name.c_str(), std::forward<F>(run))->UseRealTime();
}

template <Method M>
void register_integrate(const char* scene_name, const auto& scene) {
    const std::string name = fmt::format("integrate/{}/{}", scene_name, M::name);
    add(name, [&scene](benchmark::State& state) { bm_integrate<M>(state, scene); });
}

template <std::size_t... I>
void register_all_methods(const char* scene_name, const auto& scene, std::index_sequence<I...>) {
    (register_integrate<std::variant_alternative_t<I, AnyMethod>>(scene_name, scene), ...);
}

void register_benchmarks(const Fixture& f) {
    constexpr auto methods = std::make_index_sequence<std::variant_size_v<AnyMethod>>{};
    register_all_methods("cannon", f.cannon, methods);
    add("odeint/cannon/runge_kutta4", [&f](benchmark::State& state) {
        bm_reference(state, f, odeint_rk4<CannonSystem>, odeint_rk4<CountingSystem>);
    });
    add("odeint/cannon/euler", [&f](benchmark::State& state) {
        bm_reference(state, f, odeint_euler<CannonSystem>, odeint_euler<CountingSystem>);
    });
    add("hand/cannon/rk4", [&f](benchmark::State& state) {
        bm_reference(state, f, hand_rk4<CannonSystem>, hand_rk4<CountingSystem>);
    });
    register_all_methods("spring", f.spring, methods);
    add("csv/cannon/trajectory_csv", [&f](benchmark::State& state) { bm_trajectory_csv(state, f); });
    add("csv/cannon/bare_fmt", [&f](benchmark::State& state) { bm_bare_fmt(state, f); });
}

const std::vector<RatioSpec> ratios{
    {"our RK4 / odeint runge_kutta4 (cannon)", "integrate/cannon/rk4", "odeint/cannon/runge_kutta4", 0.8},
    {"our Euler / odeint euler (cannon)", "integrate/cannon/euler", "odeint/cannon/euler", std::nullopt},
    {"our RK4 / hand-written RK4 loop (cannon)", "integrate/cannon/rk4", "hand/cannon/rk4", 1.2},
    {"our CSV / bare fmt::format_to, per row", "csv/cannon/trajectory_csv", "csv/cannon/bare_fmt", 1.2},
};

} // namespace

} // namespace odesim::bench

int main(int argc, char** argv) {
    using namespace odesim::bench;
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 2;
    }
    const Fixture fixture;
    if (!same_work(fixture)) {
        return 1;
    }
    register_benchmarks(fixture);
    RatioReporter reporter(benchmark::CreateDefaultDisplayReporter());
    benchmark::RunSpecifiedBenchmarks(&reporter);
    if (reporter.ran()) {
        std::ostream& out = reporter.table_stream();
        reporter.print_table(out, ratios);
        out << fmt::format(
            "Same work, checked before timing: after {} steps our RK4 and Euler end within 1e-12 "
            "(relative) of odeint's\nand the hand loop's state; TrajectoryCsv and the bare fmt loop "
            "write identical bytes.\n",
            steps_per_run);
    }
    benchmark::Shutdown();
    return 0;
}
