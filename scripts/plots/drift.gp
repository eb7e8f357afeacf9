# The long run from an `odesim drift spring --series PATH` CSV: |E/E(0) - 1| (left) and the phase error
# |theta - theta(0) - omega t| (right) against the period, log-log, one line per method.
#   odesim drift spring --methods euler,rk4,verlet,symplectic-euler --periods 10000 --series drift.csv
#   gnuplot -e "in='drift.csv'; out='drift.png'" scripts/plots/drift.gp
# Variables: in (CSV path, '-' or '< cat' for stdin; default '-'), out, ttl, methods (default: all in the file).
load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
if (!exists("in")) in = '-'
eval stdin_copy('in')
if (!exists("methods")) methods = csv_methods(in)
if (!exists("ttl")) ttl = "The long run on the undamped spring"
lt_of(i) = method_lt(word(methods, i)) < 9 ? method_lt(word(methods, i)) : other_lt(i)
ok(m) = strcol(2) eq m

set output out
set multiplot layout 1,2 title ttl
set logscale xy
set format x '10^{%L}'
set format y '10^{%L}'
set xlabel 'period'
set key left top box opaque
set ylabel '|E/E(0) - 1|' noenhanced
set yrange [:10]  # a method that gains energy geometrically (Euler) leaves the plot
plot for [i=1:words(methods)] in using (ok(word(methods, i)) ? column('period') : NaN):(ok(word(methods, i)) && column('energy_error_rel') != 0 ? abs(column('energy_error_rel')) : NaN) \
     with linespoints lt lt_of(i) title word(methods, i)
set ylabel '|phase error| (rad)' noenhanced
set yrange [*:*]
plot for [i=1:words(methods)] in using (ok(word(methods, i)) ? column('period') : NaN):(ok(word(methods, i)) && column('phase_error_rad') != 0 ? abs(column('phase_error_rad')) : NaN) \
     with linespoints lt lt_of(i) title word(methods, i)
unset multiplot
system(cleanup)
