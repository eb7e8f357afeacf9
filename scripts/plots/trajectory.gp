# Side view of several `odesim cannon` or `odesim spring` trajectory CSVs, one curve per file:
# cannon: height y against horizontal distance sqrt(x^2 + z^2) from the gun (= x at azimuth 0),
# spring: displacement y against time t. The scene is recognised from the first file's header.
#   for m in euler midpoint rk4; do odesim cannon --method $m --dt 0.05 -q -o runs/$m.csv; done
#   gnuplot -e "dir='runs'; out='traj.png'" scripts/plots/trajectory.gp
#   gnuplot -e "files='runs/euler.csv runs/rk4.csv'; titles='Euler RK4'; out='traj.png'" scripts/plots/trajectory.gp
# Variables: files (blank-separated CSV paths) and titles (default: base names), or dir (<method>.csv);
#   exact: a CSV written with --exact whose closed-form columns are drawn as the exact solution (black);
#   out, ttl, xr / yr (ranges such as '0:0.7'), style (gnuplot style; default linespoints for the
#   cannon, lines for the spring), equal (1: same scale on both axes; cannon default 1),
#   zoomx (e.g. "17.4:18.9") and zoomy: add a second panel below showing that window.
load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
call plotdir . '/files_from_dir.gp' ''
if (!exists("files")) { print "trajectory.gp: set files='a.csv b.csv' or dir='DIR'"; exit status 2 }
hdr = csv_header(word(files, 1))
cannon = strstrt(hdr, 'x_m') > 0
if (!exists("ttl")) ttl = cannon ? 'Cannon: side view' : 'Spring: displacement over time'
if (!exists("style")) style = cannon ? 'linespoints' : 'lines'
if (!exists("equal")) equal = cannon

set xzeroaxis lt -1 lw 0.8
hx(x, z) = sqrt(x*x + z*z)
# (the exact clause is only added when there is an exact file: gnuplot 5.4 runs an empty plot iteration once)
if (cannon) {
    set xlabel 'horizontal distance from the gun, sqrt(x^2 + z^2)  (m)'
    set ylabel 'height y  (m)'
    PLOT = "plot for [i=1:words(files)] word(files, i) using (hx(column('x_m'), column('z_m'))):(column('y_m')) \
                 with @style lt curve_lt(i) title file_title(i)"
    EXACT = "exact using (hx(column('x_exact_m'), column('z_exact_m'))):(column('y_exact_m')) \
                 with lines lt 10 lw 1.5 title 'exact (closed form)'"
} else {
    set xlabel 'time t  (s)'
    set ylabel 'displacement y  (m)'
    PLOT = "plot for [i=1:words(files)] word(files, i) using (column('t_s')):(column('y_m')) \
                 with @style lt curve_lt(i) title file_title(i)"
    EXACT = "exact using (column('t_s')):(column('y_exact_m')) with lines lt 10 lw 1.5 title 'exact (closed form)'"
}
if (exists("exact")) { PLOT = PLOT . ", " . EXACT }

set output out
if (!exists("zoomx")) {
    set title ttl noenhanced
    if (equal) { set size ratio -1 }
    if (cannon) { set key inside left top box opaque } else { set key outside right top box opaque }
    if (exists("xr")) { eval 'set xrange [' . xr . ']' }
    if (exists("yr")) { eval 'set yrange [' . yr . ']' }
    @PLOT
} else {
    # two panels: everything on top, the zoomx (and zoomy) window below; one key on the right
    set multiplot title ttl noenhanced
    set lmargin at screen 0.09
    set rmargin at screen 0.72
    set key at screen 0.99, screen 0.93 right top box opaque
    set tmargin at screen 0.90
    set bmargin at screen 0.52
    if (exists("xr")) { eval 'set xrange [' . xr . ']' }
    if (exists("yr")) { eval 'set yrange [' . yr . ']' }
    set object 1 rectangle from first real(zoomx[1:strstrt(zoomx, ':')-1]), graph 0 \
        to first real(zoomx[strstrt(zoomx, ':')+1:]), graph 1 fillstyle solid 0.12 noborder fc rgb '#888888' behind
    @PLOT
    unset object 1
    unset key
    set tmargin at screen 0.42
    set bmargin at screen 0.11
    eval 'set xrange [' . zoomx . ']'
    if (exists("zoomy")) { eval 'set yrange [' . zoomy . ']' } else { set autoscale y }
    set label 1 'zoom on the shaded window' at graph 0.01, graph 1.06 left
    @PLOT
    unset multiplot
}
