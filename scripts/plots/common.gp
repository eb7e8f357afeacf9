# Shared set-up for the odesim plot scripts; each script loads it first with
#   load system(sprintf("dirname '%s'", ARG0)) . '/common.gp'
# Variables read here (all optional, set with gnuplot -e "name='value'; ..."):
#   out     PNG to write (default: plot.png); each script sets the output only once its input is checked
#   width, height   pixels (default 1000 x 650)
#   ttl     plot title (each script has its own default)
# Exposes:
#   method_lt(name)      line type of a built-in method (same colour/dash/point in every plot); 9 for others
#   other_lt(i)          line type of the i-th curve that is not a built-in method (21 to 40)
#   csv_header(file)     the header line of a CSV file
#   csv_methods(file)    space-separated distinct values of column 2 (method), in file order
#   eval stdin_copy('in')  if the variable in is '-' or '< cat', copy stdin to a temporary file and
#                        point in at it (a file is read once per method, a pipe only once)
#   plotdir              the directory of the scripts (for: call plotdir.'/files_from_dir.gp' PREFIX)
#   file_title(i)        word i of titles, or the base name of word i of files without .csv
#   curve_lt(i)          line type of curve i: by method name (title or file name), else a distinct one
#   cleanup              shell command removing those temporaries: system(cleanup) at the end

if (!exists("out")) out = 'plot.png'
if (!exists("width")) width = 1000
if (!exists("height")) height = 650

set terminal pngcairo size width,height enhanced font 'DejaVu Sans,12' linewidth 1.5
set datafile separator ','
set datafile missing ''
set key noenhanced
set grid xtics ytics mxtics mytics lc rgb '#dddddd' lw 0.8, lc rgb '#eeeeee' lw 0.5
set border lw 1

# One style per method, fixed across every plot: colour, dash, point.
method_names = "euler symplectic-euler midpoint heun rk4 verlet backward-euler trapezoid"
set linetype 1 lc rgb '#d62728' dt 1 pt 7  ps 0.8 lw 2    # euler
set linetype 2 lc rgb '#ff7f0e' dt 1 pt 5  ps 0.8 lw 2    # symplectic-euler
set linetype 3 lc rgb '#2ca02c' dt 1 pt 9  ps 0.9 lw 2    # midpoint
set linetype 4 lc rgb '#17becf' dt 2 pt 4  ps 1.1 lw 2    # heun (dashed: it coincides with midpoint)
set linetype 5 lc rgb '#1f77b4' dt 1 pt 11 ps 0.9 lw 2    # rk4
set linetype 6 lc rgb '#9467bd' dt 1 pt 13 ps 0.9 lw 2    # verlet
set linetype 7 lc rgb '#8c564b' dt 1 pt 2  ps 0.9 lw 2    # backward-euler
set linetype 8 lc rgb '#e377c2' dt 1 pt 3  ps 0.9 lw 2    # trapezoid
set linetype 9 lc rgb '#7f7f7f' dt 1 pt 1  ps 0.9 lw 2    # anything else
set linetype 10 lc rgb '#000000' dt 1 pt 6 ps 0.9 lw 1.5  # exact solution
set linetype 11 lc rgb '#555555' dt 3 lw 1.2              # reference lines
# Curves that are none of the methods above (the tableau library's, a user's file): line types 21 to 40,
# ten colours, solid then dashed, each with its own point.
other_colours = "#1b9e77 #d95f02 #7570b3 #e7298a #66a61e #e6ab02 #a6761d #666666 #1f78b4 #b15928"
do for [i=1:20] {
    other_dash = (i - 1) / 10 + 1  # a variable: "dt (" would open a dash pattern
    set linetype (20 + i) lc rgb word(other_colours, (i - 1) % 10 + 1) dt other_dash pt (i % 13 + 1) ps 0.9 lw 2
}
method_lt(m) = (sum [i=1:words(method_names)] (word(method_names, i) eq m ? i : 0)) > 0 ? \
               (sum [i=1:words(method_names)] (word(method_names, i) eq m ? i : 0)) : 9

other_lt(i) = 20 + (i - 1) % 20 + 1

csv_header(f) = system(sprintf("head -n 1 '%s'", f))
csv_methods(f) = system(sprintf("awk -F, 'NR > 1 && !seen[$2]++ { printf \"%%s \", $2 }' '%s'", f))

cleanup = 'true'
stdin_tmp = ''
stdin_copy(var) = sprintf("if (%s eq '-' || %s eq '< cat' || %s eq '<cat') { stdin_tmp = system('mktemp'); system('cat > ' . stdin_tmp); %s = stdin_tmp; cleanup = cleanup . ' ; rm -f ' . stdin_tmp }", var, var, var, var)

plotdir = system(sprintf("dirname '%s'", ARG0))
file_bases = ''
file_base(i) = words(file_bases) >= i ? word(file_bases, i) : system(sprintf("basename '%s' .csv", word(files, i)))
file_title(i) = (exists("titles") && words(titles) >= i) ? word(titles, i) : file_base(i)
# line type of curve i of files: its title's method, else its file name's method, else a distinct default
curve_lt(i) = method_lt(file_title(i)) < 9 ? method_lt(file_title(i)) : \
              method_lt(file_base(i)) < 9 ? method_lt(file_base(i)) : other_lt(i)
