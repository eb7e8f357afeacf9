// The benchmark's ratio table, from the runs of this one invocation.
#include "ratio_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <iostream>

namespace odesim::bench {

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    const std::size_t n = values.size();
    return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

namespace {

/// Real time per iteration of a run in nanoseconds, divided by the units of work per iteration.
std::optional<double> run_ns_per_unit(const benchmark::BenchmarkReporter::Run& run) {
    const auto units = run.counters.find(units_counter);
    if (units == run.counters.end() || !(units->second.value > 0.0)) {
        return std::nullopt;
    }
    const double ns_per_iter =
        run.GetAdjustedRealTime() / benchmark::GetTimeUnitMultiplier(run.time_unit) * 1e9;
    return ns_per_iter / units->second.value;
}

} // namespace

bool RatioReporter::ReportContext(const Context& context) {
    ran_ = true;
    return display_->ReportContext(context);
}

void RatioReporter::ReportRuns(const std::vector<Run>& runs) {
    display_->ReportRuns(runs);
    for (const Run& run : runs) {
        Times& t = times_[run.run_name.function_name];
        if (run.error_occurred) {
            t.failed = true;
            continue;
        }
        const std::optional<double> ns = run_ns_per_unit(run);
        if (!ns) {
            continue;
        }
        if (run.run_type == Run::RT_Iteration) {
            t.repetitions_ns.push_back(*ns);
        } else if (run.aggregate_name == "median") {
            t.median_ns = ns;
        } else if (run.aggregate_name == "mean") {
            t.mean_ns = ns;
        }
    }
}

std::ostream& RatioReporter::table_stream() const {
    return dynamic_cast<const benchmark::ConsoleReporter*>(display_) != nullptr ? display_->GetOutputStream()
                                                                                : display_->GetErrorStream();
}

std::optional<double> RatioReporter::ns_per_unit(std::string_view name) const {
    const auto it = times_.find(name);
    if (it == times_.end() || it->second.failed) {
        return std::nullopt;
    }
    const Times& t = it->second;
    if (!t.repetitions_ns.empty()) {
        return median(t.repetitions_ns);
    }
    return t.median_ns ? t.median_ns : t.mean_ns;
}

void RatioReporter::print_table(std::ostream& out, const std::vector<RatioSpec>& ratios) const {
    std::size_t label_width = 5;
    std::size_t reference_width = 9;
    for (const RatioSpec& r : ratios) {
        label_width = std::max(label_width, r.label.size());
        for (std::string_view name : r.references) {
            reference_width = std::max(reference_width, name.size());
        }
    }
    out << '\n'
        << "Ratios of this run: real time per step (per row for the CSV), median over repetitions, against\n"
        << "the fastest of the references listed for it; a target is the largest ratio allowed.\n"
        << fmt::format("{:<{}}  {:>10}  {:<{}}  {:>10}  {:>6}  {:>7}  {}\n", "ratio", label_width, "ours",
                       "reference", reference_width, "", "ratio", "target", "result");
    for (const RatioSpec& r : ratios) {
        std::string missing;
        auto note_missing = [&](std::string_view name) {
            const auto it = times_.find(name);
            const bool failed = it != times_.end() && it->second.failed;
            missing += fmt::format("{}{} {}", missing.empty() ? "" : ", ", name,
                                   failed ? "failed" : "was filtered out");
        };
        const std::optional<double> ours = ns_per_unit(r.ours);
        if (!ours) {
            note_missing(r.ours);
        }
        std::optional<double> reference;
        std::string_view fastest;
        for (std::string_view name : r.references) {
            const std::optional<double> ns = ns_per_unit(name);
            if (ns && (!reference || *ns < *reference)) {
                reference = ns;
                fastest = name;
            }
        }
        if (!reference) {
            for (std::string_view name : r.references) {
                note_missing(name);
            }
        }
        if (!ours || !reference) {
            out << fmt::format("{:<{}}  not computed: {}\n", r.label, label_width, missing);
            continue;
        }
        const double ratio = *ours / *reference;
        const std::string target = r.target ? fmt::format("<= {:.2f}", *r.target) : "none";
        std::string result = "(no target)";
        if (r.target) {
            result = ratio <= *r.target
                         ? "met"
                         : fmt::format("missed by {:.1f} %", (ratio / *r.target - 1.0) * 100.0);
        }
        out << fmt::format("{:<{}}  {:>7.2f} ns  {:<{}}  {:>7.2f} ns  {:>6.3f}  {:>7}  {}\n", r.label,
                           label_width, *ours, fastest, reference_width, *reference, ratio, target, result);
    }
    out << "(missed by X %: the ratio is X % above its target)\n";
    out.flush();
}

} // namespace odesim::bench
