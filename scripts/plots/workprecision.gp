# Work-precision diagram from an `odesim sweep` CSV: max_abs_error_m against the work, both log, one line
# per method and kind of row: fixed-step rows (dt_s given) as solid lines over their steps, adaptive rows
# (rtol given: an embedded pair with step-size control) as dashed lines with open points over their
# tolerances, on the same axes. Two panels: error against rhs_evals, and against ns_per_sim_s (time per
# simulated second). Rows whose status is diverged, and zero errors, are left out. Columns by name.
#   odesim sweep cannon --config scenarios/cannon-default.toml --dt-range 1e-4:0.1:13 -o sweep.csv
#   gnuplot -e "in='sweep.csv'; out='wp.png'" scripts/plots/workprecision.gp
#   odesim sweep spring --methods rk4,dopri5 --dt-range 1e-3:0.1:9 --tol-range 1e-10:1e-3:8 \
#     | gnuplot -e "in='-'; out='wp.png'" scripts/plots/workprecision.gp
# Variables: in (CSV path, '-' or '< cat' for stdin; default '-'), out, ttl, methods (default: all in the file)
if (!exists("width")) width = 1500
load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
if (!exists("in")) in = '-'
eval stdin_copy('in')
if (!exists("methods")) methods = csv_methods(in)
scene = system(sprintf("awk -F, 'NR == 2 { print $1 }' '%s'", in))
# The methods with adaptive rows (a non-empty rtol), found by the column's name.
adaptive = system(sprintf("awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == \"rtol\") c = i } NR > 1 && c && $c != \"\" && !seen[$2]++ { printf \"%%s \", $2 }' '%s'", in))
if (!exists("ttl")) ttl = sprintf("Work-precision, %s: fixed steps (solid) and step-size control (dashed, over rtol)", scene)

set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set ylabel 'max_n |p_n - p(t_n)|  (m)' noenhanced
set key outside right top box opaque
ok(m) = strcol('method') eq m && strcol('status') ne 'diverged' && column('max_abs_error_m') > 0
fixed(m) = ok(m) && strcol('rtol') eq ''
controlled(m) = ok(m) && strcol('rtol') ne ''
lt_of(i) = method_lt(word(methods, i)) < 9 ? method_lt(word(methods, i)) : other_lt(i)
index_of(m) = sum [i=1:words(methods)] (word(methods, i) eq m ? i : 0)

set output out
set multiplot layout 1,2 title ttl noenhanced
set xlabel 'work: acceleration evaluations (rhs_evals)' noenhanced
unset key
plot for [i=1:words(methods)] in using (fixed(word(methods, i)) ? column('rhs_evals') : NaN):(fixed(word(methods, i)) ? column('max_abs_error_m') : NaN) \
         with linespoints lt lt_of(i) title word(methods, i), \
     for [j=1:words(adaptive)] in using (controlled(word(adaptive, j)) ? column('rhs_evals') : NaN):(controlled(word(adaptive, j)) ? column('max_abs_error_m') : NaN) \
         with linespoints lt lt_of(index_of(word(adaptive, j))) dt 2 pt 6 title word(adaptive, j) . ' (rtol)'
set key outside right top box opaque
set xlabel 'time: integration time per simulated second (ns / s)'
plot for [i=1:words(methods)] in using (fixed(word(methods, i)) ? column('ns_per_sim_s') : NaN):(fixed(word(methods, i)) ? column('max_abs_error_m') : NaN) \
         with linespoints lt lt_of(i) title word(methods, i), \
     for [j=1:words(adaptive)] in using (controlled(word(adaptive, j)) ? column('ns_per_sim_s') : NaN):(controlled(word(adaptive, j)) ? column('max_abs_error_m') : NaN) \
         with linespoints lt lt_of(index_of(word(adaptive, j))) dt 2 pt 6 title word(adaptive, j) . ' (rtol)'
unset multiplot
system(cleanup)
