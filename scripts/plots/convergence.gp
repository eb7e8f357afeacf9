# Convergence from an `odesim sweep ... --dt-range LO:HI:N` CSV: max_abs_error_m against dt_s, log-log,
# one line per method, with dashed reference slopes (default 1, 2 and 4).
#   odesim sweep spring --config scenarios/spring-5kg.toml --dt-range 1e-4:0.1:13 -o sweep.csv
#   gnuplot -e "in='sweep.csv'; out='conv.png'" scripts/plots/convergence.gp
# Variables: in (CSV path, '-' or '< cat' for stdin; default '-'), out, ttl, methods (default: all in the file),
#   refs: "METHOD:SLOPE ..." (default "euler:1 midpoint:2 rk4:4"); each reference line has the given slope
#         and runs half a decade below the centroid (in log-log) of that method's errors above 1e-11 m,
#         i.e. above round-off. A method missing from the file gives no line.
load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
if (!exists("in")) in = '-'
eval stdin_copy('in')
if (!exists("methods")) methods = csv_methods(in)
if (!exists("refs")) refs = "euler:1 midpoint:2 rk4:4"
scene = system(sprintf("awk -F, 'NR == 2 { print $1 }' '%s'", in))
if (!exists("ttl")) ttl = sprintf("Convergence, %s: error against step size", scene)

ok(m) = strcol(2) eq m && strcol(6) ne 'diverged' && column('max_abs_error_m') > 0
above(m) = ok(m) && column('max_abs_error_m') > 1e-11

# reference lines: slope p through (lx, ly - 0.5) in log10 units
nref = words(refs)
array ref_p[nref]
array ref_lx[nref]
array ref_ly[nref]
array ref_ok[nref]
do for [i=1:nref] {
    r = word(refs, i)
    c = strstrt(r, ':')
    rm = r[1:c-1]
    ref_p[i] = real(r[c+1:])
    ref_ok[i] = 0
    stats in using (above(rm) ? log10(column('dt_s')) : NaN):(above(rm) ? log10(column('max_abs_error_m')) : NaN) nooutput
    if (exists("STATS_records") && STATS_records >= 2) {
        ref_lx[i] = STATS_mean_x
        ref_ly[i] = STATS_mean_y - 0.5
        ref_ok[i] = 1
    }
}
ref(i, x) = ref_ok[i] ? 10**(ref_ly[i] + ref_p[i]*(log10(x) - ref_lx[i])) : NaN

stats in using (column('dt_s')) nooutput
dt_lo = STATS_min
dt_hi = STATS_max
stats in using (strcol(6) ne 'diverged' && column('max_abs_error_m') > 0 ? column('max_abs_error_m') : NaN) nooutput
y_lo = STATS_min / 3
y_hi = STATS_max * 3
x_lo = dt_lo / 1.3
x_hi = dt_hi * 1.3

set title ttl noenhanced
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xrange [x_lo:x_hi]
set yrange [y_lo:y_hi]

set xlabel 'step size dt (s)'
set ylabel 'max_n |p_n - p(t_n)|  (m)' noenhanced
set key inside right bottom box opaque
set samples 200

set output out
plot for [m in methods] in using (ok(m) ? column('dt_s') : NaN):(ok(m) ? column('max_abs_error_m') : NaN) \
         with linespoints lt method_lt(m) title m, \
     for [i=1:nref] ref(i, x) with lines lt 11 lw 1.5 dt i+1 \
         title sprintf('slope %g reference', ref_p[i])
system(cleanup)
