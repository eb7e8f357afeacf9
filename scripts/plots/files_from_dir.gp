# call plotdir.'/files_from_dir.gp' 'PREFIX'   (helper of trajectory.gp, error.gp, stability_region.gp)
# If files is not set but dir is: files = dir/PREFIX<method>.csv for the known methods, in the order of
# method_names (from common.gp), then any other dir/PREFIX*.csv by name. Names are split at blanks.
# Then, whichever way files was given, file_bases = their base names without .csv.
if (!exists("files") && exists("dir")) {
    ffd_all = system(sprintf("ls -1 '%s'/%s*.csv 2>/dev/null | tr '\\n' ' '", dir, ARG1))
    files = ''
    do for [ffd_m in method_names] {
        do for [ffd_f in ffd_all] {
            if (ffd_f eq dir . '/' . ARG1 . ffd_m . '.csv') { files = files . ' ' . ffd_f }
        }
    }
    do for [ffd_f in ffd_all] {
        ffd_known = 0
        do for [ffd_m in method_names] {
            if (ffd_f eq dir . '/' . ARG1 . ffd_m . '.csv') { ffd_known = 1 }
        }
        if (!ffd_known) { files = files . ' ' . ffd_f }
    }
}
# base names of files without .csv, computed once (file_title and curve_lt read them)
if (exists("files")) {
    file_bases = system(sprintf("for f in %s; do basename \"$f\" .csv; done | tr '\n' ' '", files))
}
