// odesim_bench (scripts/bench): every method in the loop the CLI runs (the cannon's flight with its
// ground-impact event, the spring over its horizon), Boost.Odeint through both of its drivers and a
// hand-written RK4 loop on the same cannon, the trajectory CSV writer next to bare fmt; then the ratios,
// the cost model, and a check that the CLI's own ns_per_step agrees with this program's figures.
#include "ratio_table.hpp"
#include "references.hpp"

#include "analysis/comparison.hpp"
#include "analysis/timing.hpp"
#include "cli/scenes/cannon_setup.hpp"
#include "cli/scenes/measure.hpp"
#include "cli/scenes/run_options.hpp"
#include "cli/scenes/spring_setup.hpp"
#include "core/integrate.hpp"
#include "core/observers.hpp"
#include "io/output_file.hpp"
#include "io/trajectory_csv.hpp"
#include "methods/registry.hpp"
#include "scenes/cannon.hpp"
#include "scenes/spring.hpp"

#include <benchmark/benchmark.h>
#include <fmt/compile.h>
#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include <unistd.h>

namespace odesim::bench {

namespace {

/// The step of the timed runs: the cannon's default flight takes about 148,000 steps at it, long enough to
/// time, and the spring's 20 s horizon 2,000,000.
constexpr double dt_s = 1e-5;
/// Rows of the CSV benchmarks: 1000 rows of the default flight at the CLI's default step, 0.01 s.
constexpr std::int64_t csv_rows = 1000;
constexpr double csv_dt_s = 0.01;
/// Rows are buffered and written in blocks of this size, as TrajectoryCsv does.
constexpr std::size_t flush_bytes = std::size_t{1} << 16;
/// A sink that discards what it is given; OutputFile writes a device in place.
constexpr const char* discard_path = "/dev/null";

/// Exactly `steps` steps of dt, whatever the state.
Horizon fixed_steps(std::int64_t steps, double dt) {
    Horizon horizon;
    horizon.t_end_s = static_cast<double>(steps) * dt;
    horizon.max_steps = steps;
    horizon.divergence_limit = std::numeric_limits<double>::infinity();
    return horizon;
}

/// A value the compiler cannot know, as a flag read at run time is: read back through a volatile.
double at_run_time(double value) {
    volatile double v = value;
    return v;
}

/// A scene's default flags, every number read at run time (through the scene's own flag table), so that
/// no benchmark loop, ours or a reference, can fold a parameter into a constant.
template <class Setup>
typename Setup::Flags default_flags_at_run_time() {
    typename Setup::Flags flags;
    for (const auto& f : Setup::flags()) {
        if (const auto* number = std::get_if<double Setup::Flags::*>(&f.member)) {
            flags.** number = at_run_time(flags.**number);
        }
    }
    return flags;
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

/// What every benchmark reads: both scenes as the CLI sets them up (default flags), the cannon as odeint
/// sees it, the number of steps of our RK4 flight (the references take as many), and a real RK4
/// trajectory (csv_rows + 1 rows) for the CSV.
struct Fixture {
    cli::CannonSetup cannon{default_flags_at_run_time<cli::CannonSetup>()};
    cli::SpringSetup spring{default_flags_at_run_time<cli::SpringSetup>()};
    CannonSystem system{cannon.flags_given};
    std::int64_t flight_steps = 0;
    std::vector<Row> rows;

    Fixture() {
        FinalState<Cannon::StateType> last;
        flight_steps = integrate<Rk4>(cannon.scene, dt_s, cannon.horizon(cli::RunOptions{}.max_steps),
                                      cannon.event(), last)
                           .steps;
        rows.reserve(csv_rows + 1);
        Recorder recorder{rows};
        integrate<Rk4>(cannon.scene, csv_dt_s, fixed_steps(csv_rows, csv_dt_s), NoEvent{}, recorder);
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

// --- (a) odesim's loop, as the CLI runs it ---------------------------------------------------------------

/// The loop `odesim cannon|spring --dt 1e-5 --method M` times for its ns_per_step (cli/measure_loops.hpp):
/// one whole run, run(horizon, observer), over the setup's horizon (the CLI's default --max-steps) with
/// its event (the cannon's ground impact) and the divergence check, the final state kept.
template <class Setup, class Run>
void bm_loop(benchmark::State& state, const Setup& setup, const Run& run) {
    using St = typename Setup::SceneType::StateType;
    const Horizon horizon = setup.horizon(cli::RunOptions{}.max_steps);
    Outcome out;
    for (auto _ : state) {
        FinalState<St> last;
        out = run(horizon, last);
        benchmark::DoNotOptimize(last.state);
        benchmark::ClobberMemory();
    }
    if (out.status == Status::diverged) {
        state.SkipWithError("the run diverged");
        return;
    }
    set_step_counters(state, out.steps, static_cast<double>(out.rhs_evals) / static_cast<double>(out.steps));
}

/// bm_loop of the CLI's own timed loop (cli::timed_loop, compiled in the scene's setup file): the machine
/// code whose ns_per_step a run's summary reports, not a copy of the loop compiled in this file.
template <class Setup>
void bm_cli_loop(benchmark::State& state, const Setup& setup, const AnyMethod& method) {
    bm_loop(state, setup, [&](const Horizon& horizon, auto& last) {
        return cli::timed_loop(setup, method, dt_s, horizon, last);
    });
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
    driver(CountingSystem{f.system, &evaluations}, initial_array(f.cannon.scene), dt_s, f.flight_steps);
    return static_cast<double>(evaluations) / static_cast<double>(f.flight_steps);
}

/// One of the reference drivers on the cannon, from the same initial state, as many steps as our flight
/// (they step on past the ground, which costs them nothing: they check nothing).
template <class Driver, class CountedDriver>
void bm_reference(benchmark::State& state, const Fixture& f, Driver driver, CountedDriver counted) {
    const Array6 y0 = initial_array(f.cannon.scene);
    for (auto _ : state) {
        Array6 y = driver(f.system, y0, dt_s, f.flight_steps);
        benchmark::DoNotOptimize(y);
        benchmark::ClobberMemory();
    }
    set_step_counters(state, f.flight_steps, evaluations_per_step(f, counted));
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

/// The same rows formatted by bare fmt ("{}": shortest round-trip), fmt's fastest use: each value's format
/// compiled (FMT_COMPILE) and written through a plain pointer into room reserved for the row (at most 24
/// characters a value, and its separator), into a buffer written to the same kind of sink in blocks of
/// flush_bytes.
void format_rows(const std::vector<Row>& rows, fmt::memory_buffer& buffer, OutputFile& out) {
    for (const Row& r : rows) {
        const Cannon::StateType& s = r.state;
        const std::size_t size = buffer.size();
        buffer.resize(size + 7 * 25);
        char* p = fmt::format_to(buffer.data() + size, FMT_COMPILE("{}"), r.t_s);
        for (double v : {s.x(0), s.x(1), s.x(2), s.v(0), s.v(1), s.v(2)}) {
            *p++ = ',';
            p = fmt::format_to(p, FMT_COMPILE("{}"), v);
        }
        *p++ = '\n';
        buffer.resize(static_cast<std::size_t>(p - buffer.data()));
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

/// One reference as the g++ build of odeint_gxx ran it: the state it ended in (its time, which odeint_gxx
/// prints too, is not read: the ratio table's come from add_gxx_reference's benchmarks).
struct GxxFigure {
    std::string name; ///< "runge_kutta4/do_step", ...
    Array6 y;
};

/// The command line of odeint_gxx for the fixture's cannon and flight.
std::string odeint_gxx_command(const Fixture& f) {
    const Array6 y0 = initial_array(f.cannon.scene);
    std::string command =
        fmt::format("'{}' {} {}", ODEINT_GXX_EXECUTABLE, f.system.drag_rate_per_s, f.system.gravity_mps2);
    for (double c : y0) {
        command += fmt::format(" {}", c);
    }
    return command + fmt::format(" {} {}", dt_s, f.flight_steps);
}

/// Runs odeint_gxx (the references compiled by g++) on the fixture's cannon, as many steps as our flight,
/// for the same-work check (the figures of the ratio table come from add_gxx_reference's benchmarks);
/// nothing, saying why, if it fails.
std::vector<GxxFigure> run_odeint_gxx(const Fixture& f) {
    const std::string command = odeint_gxx_command(f);
    std::vector<GxxFigure> figures;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr) {
        std::cerr << "odesim_bench: cannot run " << ODEINT_GXX_EXECUTABLE << '\n';
        return {};
    }
    char name[64];
    GxxFigure g;
    while (std::fscanf(pipe, "%63s %*f %lf %lf %lf %lf %lf %lf", name, &g.y[0], &g.y[1], &g.y[2], &g.y[3],
                       &g.y[4], &g.y[5]) == 7) {
        g.name = name;
        figures.push_back(g);
    }
    if (::pclose(pipe) != 0 || figures.size() != std::size(references)) {
        std::cerr << "odesim_bench: " << ODEINT_GXX_EXECUTABLE << " failed\n";
        return {};
    }
    return figures;
}

/// Before anything is timed: the variants compared by a ratio must do the same work. Our RK4 and Euler
/// must end where odeint's (and the hand loop) end after the same steps, to round-off, and the CSV writer
/// must write byte for byte the rows the bare fmt loop writes. Returns false, saying why, otherwise.
bool same_work(const Fixture& f, const std::vector<GxxFigure>& gxx) {
    bool ok = true;
    const Horizon steps = fixed_steps(f.flight_steps, dt_s);
    auto final_state = [&]<Method M>(M) {
        FinalState<Cannon::StateType> last;
        integrate<M>(f.cannon.scene, dt_s, steps, NoEvent{}, last);
        return last.state;
    };
    const Cannon::StateType ours_rk4 = final_state(Rk4{});
    const Cannon::StateType ours_euler = final_state(Euler{});
    for (const Reference& r : references) {
        const std::string_view name = r.name;
        const Array6 y = r.harness(f.system, initial_array(f.cannon.scene), dt_s, f.flight_steps);
        const double d = relative_difference(name.starts_with("euler") ? ours_euler : ours_rk4, y);
        if (!(d <= 1e-12)) {
            std::cerr << fmt::format(
                "odesim_bench: clang's {} ends {:.3g} (relative) away from odesim's after {} steps\n", name,
                d, f.flight_steps);
            ok = false;
        }
    }
    for (const GxxFigure& g : gxx) {
        const bool euler = g.name.starts_with("euler");
        const double d = relative_difference(euler ? ours_euler : ours_rk4, g.y);
        if (!(d <= 1e-12)) {
            std::cerr << fmt::format("odesim_bench: g++'s {} ends {:.3g} (relative) away from odesim's\n",
                                     g.name, d);
            ok = false;
        }
    }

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

/// A reference compiled by g++, timed by odeint_gxx itself: each iteration runs `command` (odeint_gxx for
/// some flights of one driver), which prints the time those flights took, and reports that time (manual
/// time: the process's start is not timed); `steps` is the steps of those flights.
void bm_gxx_reference(benchmark::State& state, const std::string& command, std::int64_t steps) {
    for (auto _ : state) {
        FILE* pipe = ::popen(command.c_str(), "r");
        double total_ns = 0.0;
        double sink = 0.0;
        const bool read = pipe != nullptr && std::fscanf(pipe, "%lf %lf", &total_ns, &sink) == 2;
        if (pipe == nullptr || ::pclose(pipe) != 0 || !read) {
            state.SkipWithError("odeint_gxx failed");
            return;
        }
        state.SetIterationTime(total_ns * 1e-9);
    }
    const auto n = static_cast<double>(steps);
    state.counters[units_counter] = n;
    state.counters["time_per_step"] =
        benchmark::Counter(n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// The g++ build of DRIVER as a benchmark of this run, so that its repetitions are interleaved with ours
/// and the machine's drift falls on both sides alike.
void add_gxx_reference(const Fixture& f, const std::string& name, const std::string& driver) {
    constexpr int runs = 4;
    const std::string command = fmt::format("{} {} {}", odeint_gxx_command(f), driver, runs);
    const std::int64_t steps = f.flight_steps * runs;
    benchmark::RegisterBenchmark(name.c_str(), [command, steps](benchmark::State& state) {
        bm_gxx_reference(state, command, steps);
    })->UseManualTime();
}

template <Method M, class Setup>
void register_cli_loop(const Setup& setup) {
    const std::string name = fmt::format("cli/{}/{}", Setup::name, M::name);
    add(name, [&setup](benchmark::State& state) { bm_cli_loop(state, setup, AnyMethod{M{}}); });
}

template <class Setup, std::size_t... I>
void register_all_methods(const Setup& setup, std::index_sequence<I...>) {
    (register_cli_loop<std::variant_alternative_t<I, BuiltinMethod>>(setup), ...);
}

void register_benchmarks(const Fixture& f) {
    constexpr auto methods = std::make_index_sequence<std::variant_size_v<BuiltinMethod>>{};
    register_all_methods(f.cannon, methods);
    add("odeint/cannon/runge_kutta4/integrate_n_steps", [&f](benchmark::State& state) {
        bm_reference(state, f, odeint_n_steps<OdeintRk4, CannonSystem>,
                     odeint_n_steps<OdeintRk4, CountingSystem>);
    });
    add("odeint/cannon/runge_kutta4/do_step", [&f](benchmark::State& state) {
        bm_reference(state, f, odeint_do_step<OdeintRk4, CannonSystem>,
                     odeint_do_step<OdeintRk4, CountingSystem>);
    });
    add("odeint/cannon/runge_kutta4_classic/do_step", [&f](benchmark::State& state) {
        bm_reference(state, f, odeint_do_step<OdeintRk4Classic, CannonSystem>,
                     odeint_do_step<OdeintRk4Classic, CountingSystem>);
    });
    add("odeint/cannon/euler/integrate_n_steps", [&f](benchmark::State& state) {
        bm_reference(state, f, odeint_n_steps<OdeintEuler, CannonSystem>,
                     odeint_n_steps<OdeintEuler, CountingSystem>);
    });
    add("odeint/cannon/euler/do_step", [&f](benchmark::State& state) {
        bm_reference(state, f, odeint_do_step<OdeintEuler, CannonSystem>,
                     odeint_do_step<OdeintEuler, CountingSystem>);
    });
    add("hand/cannon/rk4", [&f](benchmark::State& state) {
        bm_reference(state, f, hand_rk4<CannonSystem>, hand_rk4<CountingSystem>);
    });
    // RK4 given by its tableau, as `--method FILE.toml` runs it.
    add("cli/cannon/tableau-rk4", [&f](benchmark::State& state) {
        static const AnyMethod tableau_rk4{TableauRk(Rk4::tableau(), Rk4::order)};
        bm_cli_loop(state, f.cannon, tableau_rk4);
    });
    // --compensated: RK4 from its tableau, its increments added by Kahan's summation, on both scenes.
    add("cli/cannon/rk4-compensated", [&f](benchmark::State& state) {
        static const AnyMethod rk4 = *compensated(AnyMethod{Rk4{}});
        bm_cli_loop(state, f.cannon, rk4);
    });
    add("cli/spring/tableau-rk4", [&f](benchmark::State& state) {
        static const AnyMethod tableau_rk4{TableauRk(Rk4::tableau(), Rk4::order)};
        bm_cli_loop(state, f.spring, tableau_rk4);
    });
    add("cli/spring/rk4-compensated", [&f](benchmark::State& state) {
        static const AnyMethod rk4 = *compensated(AnyMethod{Rk4{}});
        bm_cli_loop(state, f.spring, rk4);
    });
    for (const Reference& r : references) {
        const std::string_view name = r.name;
        add_gxx_reference(
            f, name == "hand_rk4" ? "hand-g++/cannon/rk4" : fmt::format("odeint-g++/cannon/{}", name),
            r.name);
    }
    register_all_methods(f.spring, methods);
    add("csv/cannon/trajectory_csv", [&f](benchmark::State& state) { bm_trajectory_csv(state, f); });
    add("csv/cannon/bare_fmt", [&f](benchmark::State& state) { bm_bare_fmt(state, f); });
}

/// Each reference built by both compilers: the benchmark's own (clang, as odesim) and odeint_gxx's.
const std::vector<std::string_view> odeint_rk4_drivers{
    "odeint/cannon/runge_kutta4/integrate_n_steps", "odeint/cannon/runge_kutta4/do_step",
    "odeint/cannon/runge_kutta4_classic/do_step",   "odeint-g++/cannon/runge_kutta4/integrate_n_steps",
    "odeint-g++/cannon/runge_kutta4/do_step",       "odeint-g++/cannon/runge_kutta4_classic/do_step"};
const std::vector<std::string_view> odeint_euler_drivers{
    "odeint/cannon/euler/integrate_n_steps", "odeint/cannon/euler/do_step",
    "odeint-g++/cannon/euler/integrate_n_steps", "odeint-g++/cannon/euler/do_step"};

const std::vector<RatioSpec> ratios{
    {"our RK4 (CLI loop) / odeint runge_kutta4, cannon", "cli/cannon/rk4", odeint_rk4_drivers, 1.0},
    {"our Euler (CLI loop) / odeint euler, cannon", "cli/cannon/euler", odeint_euler_drivers, 1.0},
    {"our RK4 (CLI loop) / hand-written RK4, cannon",
     "cli/cannon/rk4",
     {"hand/cannon/rk4", "hand-g++/cannon/rk4"},
     1.2},
    {"backward Euler / explicit Euler, cannon", "cli/cannon/backward-euler", {"cli/cannon/euler"}, 1.5},
    {"trapezoid / midpoint, cannon", "cli/cannon/trapezoid", {"cli/cannon/midpoint"}, 1.5},
    {"verlet / midpoint, cannon", "cli/cannon/verlet", {"cli/cannon/midpoint"}, 1.5},
    {"backward Euler / explicit Euler, spring", "cli/spring/backward-euler", {"cli/spring/euler"}, 1.5},
    {"trapezoid / midpoint, spring", "cli/spring/trapezoid", {"cli/spring/midpoint"}, 1.5},
    {"verlet / midpoint, spring", "cli/spring/verlet", {"cli/spring/midpoint"}, 1.5},
    {"our CSV / bare fmt::format_to, per row", "csv/cannon/trajectory_csv", {"csv/cannon/bare_fmt"}, 1.2},
    {"tableau RK4 / built-in rk4, cannon", "cli/cannon/tableau-rk4", {"cli/cannon/rk4"}, 1.5},
    {"RK4 --compensated / tableau RK4, cannon",
     "cli/cannon/rk4-compensated",
     {"cli/cannon/tableau-rk4"},
     1.5},
    {"RK4 --compensated / tableau RK4, spring",
     "cli/spring/rk4-compensated",
     {"cli/spring/tableau-rk4"},
     1.5},
    {"RK4 --compensated / built-in rk4, spring", "cli/spring/rk4-compensated", {"cli/spring/rk4"}, 2.0},
};

// --- the cost model
// ------------------------------------------------------------------------------------------

/// Each method's cost per step against evaluations per step × the cost of one evaluation, per scene. The
/// unit is explicit Euler's step in the same loop: one evaluation and the loop's own work (the update,
/// the divergence check, the event).
void print_cost_model(std::ostream& out, const RatioReporter& reporter) {
    out << "\nCost model: ns per step against stages x (ns per step of explicit Euler, one evaluation).\n"
        << fmt::format("{:<18} {:>6}  {:>13} {:>9} {:>7}  {:>13} {:>9} {:>7}\n", "method", "evals",
                       "cannon ns", "model", "ratio", "spring ns", "model", "ratio");
    for (const MethodInfo& m : method_infos) {
        std::string line = fmt::format("{:<18} {:>6}", m.name, m.stages);
        for (std::string_view scene : {"cannon", "spring"}) {
            const std::optional<double> ns = reporter.ns_per_unit(fmt::format("cli/{}/{}", scene, m.name));
            const std::optional<double> unit = reporter.ns_per_unit(fmt::format("cli/{}/euler", scene));
            if (!ns || !unit) {
                line += fmt::format("  {:>13} {:>9} {:>7}", "-", "-", "-");
                continue;
            }
            const double model = m.stages * *unit;
            line += fmt::format("  {:>10.2f} ns {:>6.2f} ns {:>7.2f}", *ns, model, *ns / model);
        }
        out << line << '\n';
    }
}

// --- the CLI's own figure
// ------------------------------------------------------------------------------------

/// The summary of one run of `odesim cannon ARGS -q -o /dev/null --summary F.json` as JSON text; empty if the
/// run failed.
std::string cli_summary(const std::string& args) {
    const std::filesystem::path summary =
        std::filesystem::temp_directory_path() / fmt::format("odesim_bench_{}.json", ::getpid());
    const std::string command = fmt::format("'{}' cannon {} -q -o /dev/null --summary '{}'",
                                            ODESIM_EXECUTABLE, args, summary.string());
    const int status = std::system(command.c_str());
    std::ifstream in(summary);
    std::ostringstream text;
    text << in.rdbuf();
    std::filesystem::remove(summary);
    return status == 0 ? text.str() : std::string();
}

/// A number of a summary's JSON text, or nothing.
std::optional<double> json_number(const std::string& json, std::string_view key) {
    const std::string quoted = fmt::format("\"{}\":", key);
    const std::size_t at = json.find(quoted);
    if (at == std::string::npos) {
        return std::nullopt;
    }
    return std::strtod(json.c_str() + at + quoted.size(), nullptr);
}

/// ns_per_step from the summary of one run of `odesim cannon --dt 1e-5 --method NAME` (the executable this
/// program was built with); nothing if the run failed.
std::optional<double> cli_ns_per_step(std::string_view method) {
    return json_number(cli_summary(fmt::format("--dt {} --method {}", dt_s, method)), "ns_per_step");
}

/// Our controlled dopri5 against odeint's (make_controlled + integrate_adaptive, its runge_kutta_dopri5) on
/// the default cannon, at the same rtol and atol over the same span (our flight's, to its ground impact):
/// the steps each accepts (target: ours within 15 % of odeint's), the time per accepted step, ours the CLI
/// summary's ns_per_step and odeint's timed here as the references are, the fastest of five each (target:
/// at most 1.0 × odeint's), and our controller's cost per step over our fixed-step dopri5 loop's (the CLI's
/// ns_per_step at --dt 1e-5; target ≤ 1.3). The error norms differ: ours is the RMS of err_i/(atol +
/// rtol·max(|y_i|, |ŷ_i|)), odeint's the largest err_i/(atol + rtol·(|y_i| + h·|y_i'|)). For scale, odeint's
/// own controller against its fixed-step dopri5 (do_step at 1e-5 s over the flight, fastest of 5). Reported,
/// not failed.
void print_controlled_dopri5(std::ostream& out, const Fixture& f) {
    constexpr double atol = 1e-9;
    std::optional<double> fixed;
    double odeint_fixed = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 5; ++i) {
        const std::optional<double> ns = cli_ns_per_step("dopri5");
        fixed = ns && (!fixed || *ns < *fixed) ? ns : fixed;
        const CannonSystem system = f.system;
        const Array6 y0 = initial_array(f.cannon.scene);
        odeint_fixed = std::min(odeint_fixed, median_ns_per_step(
                                                  [&] {
                                                      const Array6 y =
                                                          odeint_do_step<OdeintDopri5, CannonSystem>(
                                                              system, y0, dt_s, f.flight_steps);
                                                      timing_sink = y[0];
                                                      return f.flight_steps;
                                                  },
                                                  0.05));
    }
    out << fmt::format(
        "\nControlled Dormand-Prince 5(4) on the cannon, ours (odesim cannon --method dopri5 --rtol R "
        "--atol {}) against odeint's\n(make_controlled + integrate_adaptive, first step 1e-4 s, "
        "to our flight's end); fastest of 5 each:\n",
        atol);
    for (const double rtol : {1e-4, 1e-6, 1e-8}) {
        std::optional<double> ours_ns, steps, t_end;
        for (int i = 0; i < 5; ++i) {
            const std::string json =
                cli_summary(fmt::format("--method dopri5 --rtol {} --atol {}", rtol, atol));
            const std::optional<double> ns = json_number(json, "ns_per_step");
            ours_ns = ns && (!ours_ns || *ns < *ours_ns) ? ns : ours_ns;
            steps = json_number(json, "accepted_steps");
            t_end = json_number(json, "t_end_s");
        }
        if (!ours_ns || !steps || !t_end) {
            out << fmt::format("rtol {:g}: our run failed\n", rtol);
            continue;
        }
        const CannonSystem system = f.system;
        const Array6 y0 = initial_array(f.cannon.scene);
        std::int64_t odeint_steps = 0;
        double odeint_ns = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 5; ++i) {
            odeint_ns = std::min(odeint_ns, median_ns_per_step(
                                                [&] {
                                                    const AdaptiveEnd e = odeint_dopri5_adaptive(
                                                        system, y0, *t_end, 1e-4, atol, rtol);
                                                    timing_sink = e.y[0];
                                                    odeint_steps = e.accepted_steps;
                                                    return e.accepted_steps;
                                                },
                                                0.05));
        }
        const double step_ratio = *steps / static_cast<double>(odeint_steps);
        out << fmt::format(
            "rtol {:<6g} accepted steps {:>6.0f} against {:>6} ({:.3f}, target within 15 %: {}); "
            "ns per accepted step {:6.1f} against {:6.1f} ({:.3f}, target <= 1.0: {})",
            rtol, *steps, odeint_steps, step_ratio, std::abs(step_ratio - 1.0) <= 0.15 ? "met" : "missed",
            *ours_ns, odeint_ns, *ours_ns / odeint_ns, *ours_ns <= odeint_ns ? "met" : "missed");
        if (fixed) {
            out << fmt::format("; controller {:.2f} x our fixed-step dopri5's {:.1f} ns (target <= 1.3: {}); "
                               "odeint's {:.2f} x its fixed-step dopri5's {:.1f} ns",
                               *ours_ns / *fixed, *fixed, *ours_ns / *fixed <= 1.3 ? "met" : "missed",
                               odeint_ns / odeint_fixed, odeint_fixed);
        }
        out << '\n';
    }
}

/// The benchmark's loop (bm_cli_loop: cli::timed_loop over the cannon's flight) timed here and now, by the
/// helper the CLI's measure() times with (median_ns_per_step) for at least 0.1 s.
double loop_ns_per_step(const Fixture& f, const AnyMethod& method) {
    const Horizon horizon = f.cannon.horizon(cli::RunOptions{}.max_steps);
    return median_ns_per_step(
        [&] {
            FinalState<Cannon::StateType> last;
            const std::int64_t steps = cli::timed_loop(f.cannon, method, dt_s, horizon, last).steps;
            timing_sink = last.state.x(0);
            return steps;
        },
        0.1);
}

/// The CLI summary's ns_per_step for our RK4 and Euler on the cannon against the benchmark's loop: they must
/// agree within 10 %, or the benchmark does not time what the user runs. Each of five CLI runs is paired
/// with a timing of the benchmark's loop right after it (this machine's speed drifts by a fifth within
/// minutes, so the benchmark's figure from the repetitions above, spread over a minute or more, is not
/// compared), and the check is on the fastest of each side: noise only adds time, and this machine also
/// runs the same loop at either about its speed or about half of it, for seconds at a time (in one run the
/// five pairs' ratios were 0.63, 0.62, 0.61, 1.02 and 0.46 for RK4: the in-process loop in a slow spell
/// four times out of five, where the median of the ratios failed). The fastest of five is what each side
/// costs when the machine lets it run; the pairs' ratios are shown.
bool print_cli_agreement(std::ostream& out, const RatioReporter& reporter, const Fixture& f) {
    constexpr std::size_t pairs = 5;
    bool ok = true;
    out << fmt::format(
        "\nThe same runs through the CLI (odesim cannon --dt 1e-5 --method M --summary F, "
        "ns_per_step), {} runs, each paired\nwith a timing of the benchmark's loop right after "
        "it; the fastest of each side compared:\n",
        pairs);
    const std::pair<std::string_view, AnyMethod> methods[] = {{"rk4", AnyMethod{Rk4{}}},
                                                              {"euler", AnyMethod{Euler{}}}};
    for (const auto& [name, method] : methods) {
        const std::optional<double> repeated = reporter.ns_per_unit(fmt::format("cli/cannon/{}", name));
        std::vector<double> cli_ns, loop_ns, pair_ratios;
        for (std::size_t i = 0; i < pairs; ++i) {
            const std::optional<double> cli = cli_ns_per_step(name);
            if (!cli) {
                break;
            }
            const double loop = loop_ns_per_step(f, method);
            cli_ns.push_back(*cli);
            loop_ns.push_back(loop);
            pair_ratios.push_back(*cli / loop);
        }
        if (pair_ratios.size() < pairs) {
            out << fmt::format("{:<6} not compared: the CLI run failed\n", name);
            ok = false;
            continue;
        }
        const double cli_fastest = *std::min_element(cli_ns.begin(), cli_ns.end());
        const double loop_fastest = *std::min_element(loop_ns.begin(), loop_ns.end());
        const double ratio = cli_fastest / loop_fastest;
        const bool agree = std::abs(ratio - 1.0) <= 0.10;
        ok = ok && agree;
        out << fmt::format(
            "{:<6} CLI {:.2f} ns, benchmark's loop beside it {:.2f} ns (fastest of {}): CLI/benchmark "
            "{:.3f}, {} (the pairs' ratios {:.3f}; the repetitions above: {})\n",
            name, cli_fastest, loop_fastest, pairs, ratio, agree ? "within 10 %" : "NOT within 10 %",
            fmt::join(pair_ratios, ", "),
            repeated ? fmt::format("{:.2f} ns", *repeated) : std::string("filtered out"));
    }
    return ok;
}

// --- the references' fairness -------------------------------------------------------------------------

/// Each reference in the benchmark's form (system and state handed to it by value) against the same
/// stepper written as in odeint's examples (example_* in references.hpp), fastest of `runs` alternate runs
/// of each, built by both compilers: the harness's form must not be slower by more than
/// fairness_tolerance, or every ratio against it flatters us. This check fails the program.
bool print_fairness(std::ostream& out, const Fixture& f) {
    constexpr int runs = 11;
    const ExampleInputs in{f.system.drag_rate_per_s, f.system.gravity_mps2, initial_array(f.cannon.scene),
                           dt_s, f.flight_steps};
    struct FairnessRow {
        std::string compiler;
        std::string name;
        Fairness figures;
    };
    std::vector<FairnessRow> rows;
    for (const Reference& r : references) {
        rows.push_back({"clang", r.name, time_fairness(r, in, runs)});
    }
    bool ok = true;
    const std::string command = fmt::format("{} fairness {}", odeint_gxx_command(f), runs);
    FILE* pipe = ::popen(command.c_str(), "r");
    std::size_t gxx_rows = 0;
    if (pipe != nullptr) {
        char name[64];
        Fairness g{};
        while (std::fscanf(pipe, "%63s %lf %lf", name, &g.harness_ns, &g.example_ns) == 3) {
            rows.push_back({"g++", name, g});
            ++gxx_rows;
        }
    }
    if (pipe == nullptr || ::pclose(pipe) != 0 || gxx_rows != std::size(references)) {
        out << "\nodesim_bench: the fairness check of odeint_gxx failed to run\n";
        ok = false;
    }
    out << fmt::format(
        "\nThe references' fairness: each as the benchmark runs it (system and state handed in by value) "
        "against the\nsame stepper written as in odeint's examples (parameters read from volatiles in the "
        "timed function), fastest of {}\nalternate runs each, ns a step; the harness must not be slower by "
        "more than {:.0f} %:\n",
        runs, (fairness_tolerance - 1.0) * 100.0);
    for (const FairnessRow& r : rows) {
        const double ratio = r.figures.harness_ns / r.figures.example_ns;
        const bool fair = ratio <= fairness_tolerance;
        ok = ok && fair;
        out << fmt::format("{:<6} {:<32} harness {:6.2f}  example {:6.2f}  ratio {:.3f}  {}\n", r.compiler,
                           r.name, r.figures.harness_ns, r.figures.example_ns, ratio,
                           fair ? "fair" : "SLOWER THAN THE EXAMPLE");
    }
    return ok;
}

// --- a trajectory run against a hand-written program
// ----------------------------------------------------------

/// Wall times (s) of shell commands, run in turn (one run of each, then again, `runs` times, so that a slow
/// spell of the machine falls on all of them), the median of each; nothing if a run fails.
std::optional<std::vector<double>> median_wall_s(const std::vector<std::string>& commands, int runs) {
    std::vector<std::vector<double>> seconds(commands.size());
    for (int run = 0; run < runs; ++run) {
        for (std::size_t c = 0; c < commands.size(); ++c) {
            const auto t0 = std::chrono::steady_clock::now();
            if (std::system(commands[c].c_str()) != 0) {
                return std::nullopt;
            }
            seconds[c].push_back(
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
    }
    std::vector<double> medians;
    for (const std::vector<double>& s : seconds) {
        medians.push_back(median(s));
    }
    return medians;
}

/// `odesim cannon --drag 0 --dt 1e-6 -o /dev/null` (about 2.9 million rows; its summary, with its error
/// measurement and its timing, on stderr, as a user runs it), the same with -q (no summary: the same job
/// as the hand-written program), and csv_hand (RK4, the seven values of each row by fmt into a 64 KiB
/// buffer, fwrite): whole processes, run in turn, the median wall time of 7 runs each. Target: at most 1.0.
/// The same pair again at azimuth 30°: at azimuth 0, z and vz are zero at every row, which odesim's
/// writer writes without fmt (csv_hand formats them); at 30° no column is zero.
void print_csv_job(std::ostream& out) {
    constexpr double job_dt_s = 1e-6;
    constexpr int runs = 7;
    cli::CannonSetup::Flags flags = default_flags_at_run_time<cli::CannonSetup>();
    flags.drag_kg_per_s = 0.0;
    const cli::CannonSetup setup(flags);
    FinalState<Cannon::StateType> last;
    const std::int64_t rows =
        integrate<Rk4>(setup.scene, job_dt_s, setup.horizon(cli::RunOptions{}.max_steps), setup.event(), last)
            .steps +
        1;
    constexpr double oblique_azimuth_deg = 30.0;
    cli::CannonSetup::Flags oblique_flags = flags;
    oblique_flags.azimuth_deg = oblique_azimuth_deg;
    const cli::CannonSetup oblique(oblique_flags);
    const std::string ours =
        fmt::format("'{}' cannon --drag 0 --dt {} -o /dev/null", ODESIM_EXECUTABLE, job_dt_s);
    auto hand = [&](const cli::CannonSetup& shot) {
        const Cannon::StateType s0 = shot.scene.initial_state();
        return fmt::format("'{}' {} {} {} {} {} /dev/null >/dev/null", CSV_HAND_EXECUTABLE, s0.v(0), s0.v(1),
                           s0.v(2), flags.gravity_mps2, job_dt_s);
    };
    const std::vector<std::string> commands{ours + " 2>/dev/null", ours + " -q", hand(setup),
                                            fmt::format("{} --azimuth {} -q", ours, oblique_azimuth_deg),
                                            hand(oblique)};
    const std::optional<std::vector<double>> s = median_wall_s(commands, runs);
    out << fmt::format(
        "\nA trajectory run against a hand-written program doing the same job ({} rows, -o /dev/null, run in "
        "turn, median wall time of {} runs each):\n",
        rows, runs);
    if (!s) {
        out << "not computed: a run failed\n";
        return;
    }
    const double hand_s = (*s)[2];
    auto line = [&](std::string_view what, double seconds, double reference_s) {
        const double ratio = seconds / reference_s;
        out << fmt::format("{:<52} {:.3f} s  {:5.1f} ns per row  ratio {:.3f}, target <= 1.00: {}\n", what,
                           seconds, seconds * 1e9 / static_cast<double>(rows), ratio,
                           ratio <= 1.0 ? "met" : fmt::format("missed by {:.1f} %", (ratio - 1.0) * 100.0));
    };
    line("odesim cannon --drag 0 --dt 1e-6 -o /dev/null", (*s)[0], hand_s);
    line("the same with -q (no summary: csv_hand's job)", (*s)[1], hand_s);
    out << fmt::format("{:<52} {:.3f} s  {:5.1f} ns per row\n", "csv_hand", hand_s,
                       hand_s * 1e9 / static_cast<double>(rows));
    line("-q at --azimuth 30 (no zero column), against csv_hand", (*s)[3], (*s)[4]);
    out << fmt::format("{:<52} {:.3f} s  {:5.1f} ns per row\n", "csv_hand at azimuth 30", (*s)[4],
                       (*s)[4] * 1e9 / static_cast<double>(rows));
}

} // namespace

} // namespace odesim::bench

int main(int argc, char** argv) {
    using namespace odesim::bench;
    // Nine repetitions of 0.1 s each, in random order across all the benchmarks (Google Benchmark's random
    // interleaving), each figure the median of its nine: a ratio's two sides are measured in the same spells
    // of the machine, not one in a fast half-second and the other in a slow one. Flags given override these.
    std::vector<char*> args{argv[0]};
    std::string defaults[] = {"--benchmark_enable_random_interleaving=true", "--benchmark_repetitions=9",
                              "--benchmark_min_time=0.1", "--benchmark_display_aggregates_only=true"};
    for (std::string& d : defaults) {
        args.push_back(d.data());
    }
    args.insert(args.end(), argv + 1, argv + argc);
    int args_count = static_cast<int>(args.size());
    args.push_back(nullptr);
    argv = args.data();
    argc = args_count;
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 2;
    }
    const Fixture fixture;
    const std::vector<GxxFigure> gxx = run_odeint_gxx(fixture);
    if (gxx.empty() || !same_work(fixture, gxx)) {
        return 1;
    }
    register_benchmarks(fixture);
    RatioReporter reporter(benchmark::CreateDefaultDisplayReporter());
    benchmark::RunSpecifiedBenchmarks(&reporter);
    bool agree = true;
    if (reporter.ran()) {
        std::ostream& out = reporter.table_stream();
        reporter.print_table(out, ratios);
        print_cost_model(out, reporter);
        agree = print_cli_agreement(out, reporter, fixture);
        agree = print_fairness(out, fixture) && agree;
        print_csv_job(out);
        print_controlled_dopri5(out, fixture);
        out << fmt::format(
            "\nSame work, checked before timing: after {} steps of {} s our RK4 and Euler end within 1e-12 "
            "(relative) of\nodeint's (both drivers, both compilers) and the hand loop's state; TrajectoryCsv "
            "and the bare "
            "fmt "
            "loop write identical bytes.\n",
            fixture.flight_steps, dt_s);
    }
    benchmark::Shutdown();
    return agree ? 0 : 1;
}
