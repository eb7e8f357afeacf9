# Stability regions from `odesim stability --region METHOD` CSVs (method,re,im,abs_r on a grid):
# the contour |R(z)| = 1 of each method in the complex plane z = dt*lambda, with optional marked points.
#   for m in euler midpoint rk4; do odesim stability --region $m -o region_$m.csv; done
#   gnuplot -e "files='region_euler.csv region_midpoint.csv region_rk4.csv'; points='pts.csv'; out='stab.png'" \
#           scripts/plots/stability_region.gp
# Variables: files (blank-separated region CSVs; the method is read from each file's column 1) or
#   dir (the region_<method>.csv files in it), points (optional CSV with header re,im,label: points drawn
#   as black dots with their labels; a label starting with a method name is drawn in that method's colour;
#   an empty label draws the dot only; optional columns 4,5 = label_re,label_im put the label there, with a
#   thin leader line to the point), note (optional text printed under the plot; '|' breaks lines),
#   out, ttl, xr / yr (default: the grid of the first file).
load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
call plotdir . '/files_from_dir.gp' 'region_'
if (!exists("files") || words(files) == 0) { print "stability_region.gp: set files='region_rk4.csv ...'"; exit status 2 }
if (!exists("ttl")) ttl = 'Stability regions: |R(z)| = 1, z = dt*lambda'
nf = words(files)

# odesim writes the grid row by row (re fastest); contouring needs a blank line between rows.
grid(f) = sprintf("< awk -F, 'NR > 1 { if (NR > 2 && $3 != last) print \"\"; last = $3; print $2 \",\" $3 \",\" $4 }' '%s'", f)
fmethod(f) = system(sprintf("awk -F, 'NR == 2 { print $1; exit }' '%s'", f))

array mname[nf]
do for [i=1:nf] { mname[i] = fmethod(word(files, i)) }

# extract each |R| = 1 contour into a datablock $C<i>
set contour base
set cntrparam levels discrete 1
set cntrparam linear
unset surface
set view map
do for [i=1:nf] {
    set table $T
    splot grid(word(files, i)) using 1:2:3 with lines notitle
    unset table
    # the table is blank-separated whatever the datafile separator: rewrite it as re,im lines
    eval sprintf('set print $C%d', i)
    do for [k=1:|$T|] {
        line = $T[k]
        print (words(line) >= 2 && line[1:1] ne '#') ? word(line, 1) . ',' . word(line, 2) : ''
    }
    unset print
}
unset contour

stats word(files, 1) using (column('re')):(column('im')) nooutput
if (!exists("xr")) { xr = sprintf('%g:%g', STATS_min_x, STATS_max_x) }
if (!exists("yr")) { yr = sprintf('%g:%g', STATS_min_y, STATS_max_y) }
eval 'set xrange [' . xr . ']'
eval 'set yrange [' . yr . ']'

set title ttl noenhanced
set xlabel 'Re(z) = Re(dt*lambda)'
set ylabel 'Im(z) = Im(dt*lambda)'
set size ratio -1
set xzeroaxis lt -1 lw 1
set yzeroaxis lt -1 lw 1
set key outside right top box opaque
# note: lines separated by '|', printed under the plot
if (exists("note")) {
    note_rest = note
    note_n = 0
    array note_line[20]
    while (strlen(note_rest) > 0 && note_n < 20) {
        note_n = note_n + 1
        c = strstrt(note_rest, '|')
        note_line[note_n] = c ? note_rest[1:c-1] : note_rest
        note_rest = c ? note_rest[c+1:] : ''
    }
    set bmargin note_n + 4
    do for [i=1:note_n] {
        set label 90+i note_line[i] at character 1, character (note_n - i + 1) left noenhanced font ',10'
    }
}

side(m) = m eq 'backward-euler' ? ' (stable outside)' : m eq 'trapezoid' ? ' (stable for Re z < 0)' : ' (stable inside)'
label_lt(s) = method_lt(word(s, 1)) < 9 ? method_lt(word(s, 1)) : 10
has_points = exists("points") ? 1 : 0
# label position: columns 4,5 (label_re,label_im) when given, drawn with a thin leader line to the point;
# otherwise just right of the point
lx(c) = valid(4) ? column(4) : column('re')
ly(c) = valid(5) ? column(5) : column('im')
set style textbox opaque noborder margins 1,1
set style line 20 lc rgb '#999999' lw 1 dt 1

# (point clauses only with a points file: gnuplot 5.4 runs an empty plot iteration once)
PLOT = "plot for [i=1:nf] sprintf('$C%d', i) using 1:2 with lines lt method_lt(mname[i]) lw 2.5 title mname[i] . side(mname[i])"
if (has_points) {
    PLOT = PLOT . ", \
     points using (column('re')):(column('im')):(valid(4) ? column(4) - column('re') : NaN):(valid(5) ? column(5) - column('im') : NaN) \
         with vectors nohead ls 20 notitle, \
     points using (column('re')):(column('im')) with points pt 7 ps 1.3 lc rgb 'black' title 'z = dt*lambda (marked)', \
     points using (lx(0)):(ly(0)):(strcol(3)):(label_lt(strcol(3))) \
         with labels left offset 0.5,0 font ',10' tc variable boxed noenhanced notitle"
}
set output out
@PLOT
