# Error over time from several trajectory CSVs written with --exact: err_m = |p_n - p(t_n)| against t_s,
# log y, one curve per file (rows with zero error, such as t = 0, are left out).
#   for m in euler midpoint rk4; do odesim spring --method $m --dt 0.01 --exact -q -o runs/$m.csv; done
#   gnuplot -e "dir='runs'; out='err.png'" scripts/plots/error.gp
# Variables: files (blank-separated CSV paths) and titles (default: base names), or dir (<method>.csv);
#   out, ttl, xr / yr (ranges such as '1e-12:1'), style (default lines).
load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
call plotdir . '/files_from_dir.gp' ''
if (!exists("files")) { print "error.gp: set files='a.csv b.csv' or dir='DIR'"; exit status 2 }
if (strstrt(csv_header(word(files, 1)), 'err_m') == 0) {
    print sprintf("error.gp: %s has no err_m column: write the trajectories with --exact", word(files, 1))
    exit status 2
}
if (!exists("ttl")) ttl = 'Error against the closed form over time'
if (!exists("style")) style = 'lines'

set title ttl noenhanced
set logscale y
set format y '10^{%L}'
set xlabel 'time t  (s)'
set ylabel 'error |p_n - p(t_n)|  (m)'
set key outside right top box opaque
if (exists("xr")) { eval 'set xrange [' . xr . ']' }
if (exists("yr")) { eval 'set yrange [' . yr . ']' }
pos(e) = e > 0 ? e : NaN

set output out
plot for [i=1:words(files)] word(files, i) using (column('t_s')):(pos(column('err_m'))) \
         with @style lt curve_lt(i) title file_title(i)
