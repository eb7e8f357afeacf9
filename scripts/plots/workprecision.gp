# Work-precision diagram from an `odesim sweep` CSV: max_abs_error_m against ns_per_sim_s, both log,
# one line per method (rows whose status is diverged, and zero errors, are left out).
#   odesim sweep cannon --config scenarios/cannon-default.toml --dt-range 1e-4:0.1:13 -o sweep.csv
#   gnuplot -e "in='sweep.csv'; out='wp.png'" scripts/plots/workprecision.gp
#   odesim sweep spring --dt-range 1e-4:0.1:13 | gnuplot -e "in='-'; out='wp.png'" scripts/plots/workprecision.gp
# Variables: in (CSV path, '-' or '< cat' for stdin; default '-'), out, ttl, methods (default: all in the file)
load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
if (!exists("in")) in = '-'
eval stdin_copy('in')
if (!exists("methods")) methods = csv_methods(in)
scene = system(sprintf("awk -F, 'NR == 2 { print $1 }' '%s'", in))
if (!exists("ttl")) ttl = sprintf("Work-precision, %s: error against cost (fixed step, dt log-spaced)", scene)

set title ttl noenhanced
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'cost: integration time per simulated second (ns / s)'
set ylabel 'max_n |p_n - p(t_n)|  (m)' noenhanced
set key outside right top box opaque
ok(m) = strcol(2) eq m && strcol(6) ne 'diverged' && column('max_abs_error_m') > 0

set output out
plot for [i=1:words(methods)] in using (ok(word(methods, i)) ? column('ns_per_sim_s') : NaN):(ok(word(methods, i)) ? column('max_abs_error_m') : NaN) \
     with linespoints lt (method_lt(word(methods, i)) < 9 ? method_lt(word(methods, i)) : other_lt(i)) title word(methods, i)
system(cleanup)
