// `odesim sweep cannon|spring`: one tidy row per point of a grid — every value of every scene flag given as
// a list or a range, times the methods, times the steps — with error, cost and the scene's parameters: the
// data of a work-precision diagram, or of a parameter study. The points run on a pool of threads; the rows
// are written in grid order as they finish, through a window of bounded size.
#include "cli/base/command.hpp"
#include "cli/commands/study.hpp"
#include "cli/flags/flags.hpp"
#include "cli/scenes/measure.hpp"
#include "cli/scenes/run_options.hpp"
#include "io/ordered_rows.hpp"
#include "io/output_file.hpp"
#include "io/progress.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <thread>
#include <utility>

namespace odesim::cli {

namespace {

/// The seed report's accuracy steps.
const std::vector<double> seed_steps{0.01, 0.05, 0.1};

/// Timing per row: at least this long (s), so a sweep of the seed's cases stays well under a second.
constexpr double sweep_timing_s = 0.005;

/// The row keys every sweep row has before the scene's key and its parameters, and the note after them.
constexpr const char* row_keys[] = {"scene",
                                    "method",
                                    "dt_s",
                                    "steps",
                                    "rhs_evals",
                                    "status",
                                    "mean_rel_error_pct",
                                    "max_abs_error_m",
                                    "rms_error_m",
                                    "final_error_m",
                                    "predicted_max_abs_error_m",
                                    "predicted_final_error_m",
                                    "motion_scale_m",
                                    "error_of_scale_pct",
                                    "warning",
                                    "ns_per_step"};

/// A grid's rows, at most: far beyond any run's patience, well within std::size_t's range.
constexpr double max_grid_rows = 1e12;

/// A sweep of more rows than this says first how many, and what they will cost.
constexpr std::size_t announced_rows = 1'000'000;

/// Rows a big sweep measures to estimate the whole: spread over the grid, as its points differ.
constexpr std::size_t sampled_rows = 16;

/// "odesim: sweep: 4e+10 rows, about 3.2e+06 s (37 days) on 2 threads and 6.2 TB of CSV, estimated from 16 of
/// its rows": the rows of this process, their time on `threads` and their size, from sampled_rows of them,
/// run and formatted as the sweep will.
template <class Rows>
std::string announcement(const Rows& rows, std::size_t threads) {
    typename Rows::Cache cache{};
    double seconds = 0.0;
    double bytes = 0.0;
    for (std::size_t k = 0; k < sampled_rows; ++k) {
        const std::size_t i = 1 + k * (rows.rows() - 1) / sampled_rows; // not 0: its line has the header
        const double start = Progress::steady_clock_s();
        bytes += static_cast<double>(rows.line(i, cache).size());
        seconds += Progress::steady_clock_s() - start;
    }
    const auto n = static_cast<double>(rows.rows());
    const double total_s = seconds / static_cast<double>(sampled_rows) * n / static_cast<double>(threads);
    const double total_bytes = bytes / static_cast<double>(sampled_rows) * n;
    const std::string readable = total_s >= 86400.0  ? fmt::format(" ({:.3g} days)", total_s / 86400.0)
                                 : total_s >= 3600.0 ? fmt::format(" ({:.3g} h)", total_s / 3600.0)
                                                     : "";
    const double gb = total_bytes / 1e9;
    const std::string size = gb >= 1000.0 ? fmt::format("{:.3g} TB", gb / 1000.0)
                             : gb >= 1.0  ? fmt::format("{:.3g} GB", gb)
                                          : fmt::format("{:.3g} MB", total_bytes / 1e6);
    return fmt::format(
        "odesim: sweep: {} rows, about {:.3g} s{} on {} thread{} and {} of CSV, estimated from {} of "
        "its rows (-q: no word of it)",
        rows.rows(), total_s, readable, threads, threads == 1 ? "" : "s", size, sampled_rows);
}

/// One run of a scene point: a method at a fixed step, or a pair at a tolerance.
struct RunSpec {
    AnyMethod method;
    double value; ///< the step (s), or the relative tolerance
    bool adaptive;
};

/// One grid point: a scene point and one of its runs.
struct GridPoint {
    std::size_t scene;
    std::size_t run;
};

/// The sweep's own flags, beside the study's.
struct SweepFlags {
    std::int64_t jobs = 0;                   ///< 0: one per core
    std::array<std::int64_t, 2> chunk{1, 1}; ///< --chunk K/N
};

/// The runs of every scene point, in the rows' order: each method at each step (the steps given, or the
/// seed's when no tolerance is), then each pair at each tolerance (study_methods: which methods).
std::vector<RunSpec> run_specs(const StudyOptions& opt, const std::vector<double>& steps) {
    const StudyMethods chosen = study_methods(opt);
    std::vector<RunSpec> runs;
    for (const AnyMethod& m : chosen.methods) {
        for (const double dt : chosen.fixed ? steps : std::vector<double>{}) {
            runs.push_back({m, dt, false});
        }
        for (const double rtol : is_adaptive_pair(m) ? opt.tol.tolerances : std::vector<double>{}) {
            runs.push_back({m, rtol, true});
        }
    }
    return runs;
}

template <SceneSetup Setup>
class Sweep {
public:
    using Flags = typename Setup::Flags;
    using S = typename Setup::SceneType;
    /// A worker's scene point and its setup, kept between the rows of one point (write_in_order's cache).
    using Cache = std::optional<std::pair<std::size_t, Setup>>;

    Sweep(const SceneGrid<Flags>& grid, const StudyOptions& opt, std::vector<RunSpec> runs)
        : grid_(grid), opt_(opt), runs_(std::move(runs)) {}

    /// Every row of the grid.
    std::size_t grid_rows() const { return grid_.points() * runs_.size(); }

    /// The rows this process writes: those of its chunk (--chunk K/N: rows [(K-1)·R/N, K·R/N) of the R
    /// rows of the grid), or all.
    void set_chunk(std::size_t k, std::size_t n) {
        const std::size_t all = grid_rows();
        begin_ = (k - 1) * all / n;
        end_ = k * all / n;
    }
    std::size_t rows() const { return end_ - begin_; }

    /// Row r in grid order: the scene point varies slowest, then the run (the method, then its steps and
    /// tolerances).
    GridPoint point(std::size_t r) const { return {r / runs_.size(), r % runs_.size()}; }

    /// The CSV line of the i-th row written (with the header line first for i = 0). `setup` caches the
    /// scene point's setup between the rows of one worker.
    std::string line(std::size_t i, Cache& setup) const {
        const std::size_t r = begin_ + i;
        const GridPoint p = point(r);
        if (!setup || setup->first != p.scene) {
            setup.emplace(p.scene, Setup(grid_.at(p.scene, Setup::flags())));
        }
        const Summary row = measure_row(setup->second, runs_[p.run]);
        return i == 0 ? to_csv(row) : to_csv_row(row); // the header with the first row written
    }

private:
    const SceneGrid<Flags>& grid_;
    const StudyOptions& opt_;
    std::vector<RunSpec> runs_;
    std::size_t begin_ = 0;
    std::size_t end_ = grid_rows();

    /// Why a single run would refuse this step on this scene point (longer than the run, more steps than
    /// --max-steps), or "" when it would not.
    std::string refusal(const Setup& setup, double dt) const {
        return step_refusal(setup.span_s(), setup.span_text(), dt, opt_.max_steps);
    }

    /// With a target (the cannon's --target): the row's miss_m, hit and hit_radius_m, from the run's summary
    /// (empty for a refused row), so that a --hit-radius list gives rows that differ.
    static void add_target_columns(Summary& row, const Setup& setup, const Summary* measured) {
        if constexpr (requires { setup.flags_given.target; }) {
            if (setup.flags_given.target) {
                for (const char* key : {"miss_m", "hit", "hit_radius_m"}) {
                    measured != nullptr ? copy_field(row, *measured, key) : row.add(key, SummaryValue{});
                }
            }
        }
    }

    /// The run's measurement: at its fixed step, or adaptive at its tolerance.
    Measured measured(const Setup& setup, const RunSpec& run, Comparison<S>& comparison) const {
        RunOutput<S> none;
        const double timing_s = opt_.no_timing ? 0.0 : sweep_timing_s;
        if (!run.adaptive) {
            return measure(setup, run.method, run.value, opt_.max_steps, comparison, none, timing_s,
                           opt_.warn_above_pct, Predict::yes);
        }
        AdaptiveStats stats;
        Measured m =
            measure_adaptive(setup, adaptive_pair(run.method), study_plan(opt_, run.method, run.value),
                             opt_.max_steps, comparison, none, timing_s, opt_.warn_above_pct, stats);
        m.summary.add("rtol", run.value);
        return m;
    }

    Summary measure_row(const Setup& setup, const RunSpec& run) const {
        const AnyMethod& method = run.method;
        Summary row;
        const std::string refused = run.adaptive ? std::string() : refusal(setup, run.value);
        if (!refused.empty()) {
            for (const char* key : row_keys) {
                const std::string_view k = key;
                row.add(key, k == "scene"    ? SummaryValue(std::string(Setup::name))
                             : k == "method" ? SummaryValue(std::string(info(method).name))
                             : k == "dt_s"   ? SummaryValue(run.value)
                             : k == "status" ? SummaryValue(std::string("refused"))
                                             : SummaryValue{});
            }
            row.add("ns_per_sim_s", SummaryValue{});
            row.add(Setup::sweep_key, SummaryValue{});
            add_target_columns(row, setup, nullptr);
            add_parameter_columns(row, setup);
            row.add("rtol", SummaryValue{});
            row.add("note", refused);
            return row;
        }
        Comparison<S> comparison(setup.scene);
        const Measured m = measured(setup, run, comparison);
        for (const char* key : row_keys) {
            copy_field(row, m.summary, key);
        }
        // cost of one simulated second: the run's time over the time it covered
        const SummaryValue* ns = m.summary.find("ns_per_step");
        std::optional<double> ns_per_sim_s;
        if (std::holds_alternative<double>(*ns) && m.outcome.t_end_s > 0.0) {
            ns_per_sim_s = std::get<double>(*ns) * static_cast<double>(m.outcome.steps) / m.outcome.t_end_s;
        }
        row.add("ns_per_sim_s", ns_per_sim_s);
        copy_field(row, m.summary, Setup::sweep_key);
        add_target_columns(row, setup, &m.summary);
        add_parameter_columns(row, setup);
        copy_field(row, m.summary, "rtol"); // an adaptive row's; empty on a fixed-step one
        row.add("note", SummaryValue{});
        return row;
    }
};

template <SceneSetup Setup>
int run_sweep(const SceneGrid<typename Setup::Flags>& grid, const StudyOptions& opt, const SweepFlags& flags,
              const RunBounds& bounds) {
    std::vector<RunSpec> runs = run_specs(opt, opt.steps_or(seed_steps));
    double rows_in_grid = static_cast<double>(runs.size()); // no overflow: a double
    for (std::size_t i : grid.order) {
        check_points(grid.values[i].size(), std::string(Setup::flags()[i].name).c_str(), bounds);
        rows_in_grid *= static_cast<double>(grid.values[i].size());
    }
    if (rows_in_grid > max_grid_rows) {
        throw UsageError(
            fmt::format("sweep: the grid has {:.3g} rows; allowed: at most {:.0e} (fewer values)",
                        rows_in_grid, max_grid_rows));
    }
    check_points(grid.points(), "sweep: the grid's scene points", bounds); // after: it cannot overflow now
    Sweep<Setup> rows(grid, opt, std::move(runs));
    rows.set_chunk(static_cast<std::size_t>(flags.chunk[0]), static_cast<std::size_t>(flags.chunk[1]));
    OutputFile out(opt.output_path);
    const std::size_t threads = flags.jobs > 0 ? static_cast<std::size_t>(flags.jobs)
                                               : std::max(1U, std::thread::hardware_concurrency());
    if (!opt.quiet && rows.rows() > announced_rows) {
        fmt::print(stderr, "{}\n", announcement(rows, threads));
    }
    Progress progress(static_cast<double>(rows.rows()), opt.quiet ? nullptr : Progress::stderr_if_terminal(),
                      Progress::Counting::rows);
    write_in_order(rows, threads, out,
                   [&](std::size_t written) { progress.show(static_cast<double>(written)); });
    progress.clear();
    out.commit();
    return exit_ok;
}

} // namespace

Runner setup_sweep(CLI::App& app) {
    auto opt = std::make_shared<StudyOptions>();
    auto flags = std::make_shared<SweepFlags>();
    add_study(app, *opt,
              {.dt_default = fmt::format("{}", fmt::join(seed_steps, ",")),
               .grid = true,
               .verdict = true,
               .timing = true,
               .quiet = true,
               .target = true,
               .tolerances = true,
               .compensated = true},
              [flags](CLI::App& sub) {
                  add_jobs(sub, flags->jobs);
                  add_chunk(sub, flags->chunk);
              });
    return study_runner(opt, [opt, flags](const RunBounds& bounds) {
        if (const std::optional<int> code =
                opt->scene.visit_grid([&]<SceneSetup Setup>(std::type_identity<Setup>, const auto& grid) {
                    return run_sweep<Setup>(grid, *opt, *flags, bounds);
                })) {
            return *code;
        }
        throw UsageError(
            fmt::format("sweep: a scene is required; allowed: odesim sweep {} [flags]", scene_names("|")));
    });
}

} // namespace odesim::cli
