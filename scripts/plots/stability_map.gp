# Measured stability maps from `odesim stability --map METHOD` CSVs (method,re,im,bounded,growth_per_step,
# theory_abs_r): per method, the points where the damped spring stayed bounded shaded, and the theory's
# |R(z)| = 1 drawn over them (for methods with a stability function; symplectic Euler and Verlet have none:
# their shading is the only map there is). One panel per file, in a grid.
#   for m in euler midpoint rk4 verlet; do odesim stability --map $m -o map_$m.csv; done
#   gnuplot -e "dir='.'; out='maps.png'" scripts/plots/stability_map.gp
# Variables: files (blank-separated map CSVs) or dir (the map_<method>.csv files in it), cols (panels
#   per row, default 4), out, ttl, width, height.
load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
call plotdir . '/files_from_dir.gp' 'map_'
if (!exists("files") || words(files) == 0) { print "stability_map.gp: set files='map_rk4.csv ...'"; exit status 2 }
if (!exists("ttl")) ttl = 'Measured stability maps (shaded: bounded over the run) and |R(z)| = 1 (line)'
if (!exists("cols")) cols = 4
nf = words(files)
rows = (nf + cols - 1) / cols

fmethod(f) = system(sprintf("awk -F, 'NR == 2 { print $1; exit }' '%s'", f))
has_theory(f) = system(sprintf("awk -F, 'NR == 2 { print ($6 != \"\") ? 1 : 0; exit }' '%s'", f)) + 0
# the grid row by row with blank lines between rows (for contouring), columns re, im, bounded (1/0), |R|
grid(f) = sprintf("< awk -F, 'NR > 1 { if (NR > 2 && $3 != last) print \"\"; last = $3; print $2 \",\" $3 \",\" ($4 == \"true\" ? 1 : 0) \",\" ($6 == \"\" ? 0 : $6) }' '%s'", f)

# each theory contour |R| = 1 into a datablock $C<i>
set contour base
set cntrparam levels discrete 1
set cntrparam linear
unset surface
set view map
do for [i=1:nf] {
    eval sprintf('set print $C%d', i)
    print ''
    set print
    if (has_theory(word(files, i))) {
        set table $T
        splot grid(word(files, i)) using 1:2:4 with lines notitle
        unset table
        eval sprintf('set print $C%d', i)
        do for [k=1:|$T|] {
            line = $T[k]
            print (words(line) >= 2 && line[1:1] ne '#') ? word(line, 1) . ',' . word(line, 2) : ''
        }
        set print
    }
}
unset contour
unset view

if (!exists("width")) width = 300 * cols
if (!exists("height")) height = 300 * rows + 60
set terminal pngcairo size width, height font 'Sans,9'
set output out
set datafile separator ','
set multiplot layout rows, cols title ttl noenhanced
set palette defined (0 '#ffffff', 1 '#9ecae1')
unset colorbox
set cbrange [0:1]
set size ratio -1
set xtics 1
set ytics 1
set xlabel 'Re z'
set ylabel 'Im z'
do for [i=1:nf] {
    f = word(files, i)
    set title fmethod(f) noenhanced
    if (has_theory(f)) {
        plot grid(f) using 1:2:3 with image notitle, \
             sprintf('$C%d', i) using 1:2 with lines lc rgb '#d62728' lw 1.5 notitle
    } else {
        plot grid(f) using 1:2:3 with image notitle
    }
}
unset multiplot
system(cleanup)
