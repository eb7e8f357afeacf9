#!/usr/bin/env bash
# Command-line tests of odesim: invalid numbers. Every numeric flag of every subcommand, tried with each
# kind of value that is invalid for it, and a few other spellings and steps that do not fit the run: exit 2,
# one "odesim: error: ..." line on stderr naming the flag and the value, nothing on stdout, no file written.
# Each case_<name> is one CTest test, cli.<name>; harness.sh has the helpers and the command line
# (bad_number_test.sh --list | bad_number_test.sh ODESIM SCENARIOS CASE).
source "$(dirname "${BASH_SOURCE[0]}")/harness.sh" || exit 1

# expect_bad_value FLAG VALUE -- ARGS...: `odesim ARGS... FLAG VALUE` is a usage error whose message names
# the flag ("FLAG:") and quotes the value ('VALUE').
expect_bad_value() {
    local flag=$1 value=$2
    [[ "${3:-}" == "--" ]] || fail "expect_bad_value FLAG VALUE -- ARGS..."
    shift 3
    expect_usage_error "$flag:" "'$value'" -- "$@" "$flag" "$value"
}

# ---------------------------------------------------------------------------------------------------------
# Every numeric flag of the scenes (the studies and aim share these validators), then the numeric flags of
# the other subcommands. A real flag is tried with the kinds of value that are invalid for it (a flag that
# allows 0 is not tried with 0), named by the case's last word:
#   text abc, empty "", nan, inf, ninf -inf, neg -1, zero 0, huge 1e300, nhuge -1e300, overflow 1e999
#   (a positive number: all but nhuge; >= 0: all but zero and nhuge; either sign: all but neg and zero).
# A whole-number flag (>= 1) has its own set:
#   text abc, empty "", neg -1, zero 0, huge 99999999999999999999, frac 1.5, exp 1e3, nan.

# cannon --mass: a positive number.
case_bad_cannon_mass_text()     { expect_bad_value --mass abc   -- cannon "${OUTS[@]}"; }
case_bad_cannon_mass_empty()    { expect_bad_value --mass ""    -- cannon "${OUTS[@]}"; }
case_bad_cannon_mass_nan()      { expect_bad_value --mass nan   -- cannon "${OUTS[@]}"; }
case_bad_cannon_mass_inf()      { expect_bad_value --mass inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_mass_ninf()     { expect_bad_value --mass -inf  -- cannon "${OUTS[@]}"; }
case_bad_cannon_mass_neg()      { expect_bad_value --mass -1    -- cannon "${OUTS[@]}"; }
case_bad_cannon_mass_zero()     { expect_bad_value --mass 0     -- cannon "${OUTS[@]}"; }
case_bad_cannon_mass_huge()     { expect_bad_value --mass 1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_mass_overflow() { expect_bad_value --mass 1e999 -- cannon "${OUTS[@]}"; }

# cannon --powder: a positive number.
case_bad_cannon_powder_text()     { expect_bad_value --powder abc   -- cannon "${OUTS[@]}"; }
case_bad_cannon_powder_empty()    { expect_bad_value --powder ""    -- cannon "${OUTS[@]}"; }
case_bad_cannon_powder_nan()      { expect_bad_value --powder nan   -- cannon "${OUTS[@]}"; }
case_bad_cannon_powder_inf()      { expect_bad_value --powder inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_powder_ninf()     { expect_bad_value --powder -inf  -- cannon "${OUTS[@]}"; }
case_bad_cannon_powder_neg()      { expect_bad_value --powder -1    -- cannon "${OUTS[@]}"; }
case_bad_cannon_powder_zero()     { expect_bad_value --powder 0     -- cannon "${OUTS[@]}"; }
case_bad_cannon_powder_huge()     { expect_bad_value --powder 1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_powder_overflow() { expect_bad_value --powder 1e999 -- cannon "${OUTS[@]}"; }

# cannon --force-per-kg: a positive number.
case_bad_cannon_force_per_kg_text()     { expect_bad_value --force-per-kg abc   -- cannon "${OUTS[@]}"; }
case_bad_cannon_force_per_kg_empty()    { expect_bad_value --force-per-kg ""    -- cannon "${OUTS[@]}"; }
case_bad_cannon_force_per_kg_nan()      { expect_bad_value --force-per-kg nan   -- cannon "${OUTS[@]}"; }
case_bad_cannon_force_per_kg_inf()      { expect_bad_value --force-per-kg inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_force_per_kg_ninf()     { expect_bad_value --force-per-kg -inf  -- cannon "${OUTS[@]}"; }
case_bad_cannon_force_per_kg_neg()      { expect_bad_value --force-per-kg -1    -- cannon "${OUTS[@]}"; }
case_bad_cannon_force_per_kg_zero()     { expect_bad_value --force-per-kg 0     -- cannon "${OUTS[@]}"; }
case_bad_cannon_force_per_kg_huge()     { expect_bad_value --force-per-kg 1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_force_per_kg_overflow() { expect_bad_value --force-per-kg 1e999 -- cannon "${OUTS[@]}"; }

# cannon --contact-time: a positive number.
case_bad_cannon_contact_time_text()     { expect_bad_value --contact-time abc   -- cannon "${OUTS[@]}"; }
case_bad_cannon_contact_time_empty()    { expect_bad_value --contact-time ""    -- cannon "${OUTS[@]}"; }
case_bad_cannon_contact_time_nan()      { expect_bad_value --contact-time nan   -- cannon "${OUTS[@]}"; }
case_bad_cannon_contact_time_inf()      { expect_bad_value --contact-time inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_contact_time_ninf()     { expect_bad_value --contact-time -inf  -- cannon "${OUTS[@]}"; }
case_bad_cannon_contact_time_neg()      { expect_bad_value --contact-time -1    -- cannon "${OUTS[@]}"; }
case_bad_cannon_contact_time_zero()     { expect_bad_value --contact-time 0     -- cannon "${OUTS[@]}"; }
case_bad_cannon_contact_time_huge()     { expect_bad_value --contact-time 1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_contact_time_overflow() { expect_bad_value --contact-time 1e999 -- cannon "${OUTS[@]}"; }

# cannon --azimuth: a number of either sign.
case_bad_cannon_azimuth_text()     { expect_bad_value --azimuth abc    -- cannon "${OUTS[@]}"; }
case_bad_cannon_azimuth_empty()    { expect_bad_value --azimuth ""     -- cannon "${OUTS[@]}"; }
case_bad_cannon_azimuth_nan()      { expect_bad_value --azimuth nan    -- cannon "${OUTS[@]}"; }
case_bad_cannon_azimuth_inf()      { expect_bad_value --azimuth inf    -- cannon "${OUTS[@]}"; }
case_bad_cannon_azimuth_ninf()     { expect_bad_value --azimuth -inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_azimuth_huge()     { expect_bad_value --azimuth 1e300  -- cannon "${OUTS[@]}"; }
case_bad_cannon_azimuth_nhuge()    { expect_bad_value --azimuth -1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_azimuth_overflow() { expect_bad_value --azimuth 1e999  -- cannon "${OUTS[@]}"; }

# cannon --elevation: a positive number.
case_bad_cannon_elevation_text()     { expect_bad_value --elevation abc   -- cannon "${OUTS[@]}"; }
case_bad_cannon_elevation_empty()    { expect_bad_value --elevation ""    -- cannon "${OUTS[@]}"; }
case_bad_cannon_elevation_nan()      { expect_bad_value --elevation nan   -- cannon "${OUTS[@]}"; }
case_bad_cannon_elevation_inf()      { expect_bad_value --elevation inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_elevation_ninf()     { expect_bad_value --elevation -inf  -- cannon "${OUTS[@]}"; }
case_bad_cannon_elevation_neg()      { expect_bad_value --elevation -1    -- cannon "${OUTS[@]}"; }
case_bad_cannon_elevation_zero()     { expect_bad_value --elevation 0     -- cannon "${OUTS[@]}"; }
case_bad_cannon_elevation_huge()     { expect_bad_value --elevation 1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_elevation_overflow() { expect_bad_value --elevation 1e999 -- cannon "${OUTS[@]}"; }

# cannon --drag: a number >= 0.
case_bad_cannon_drag_text()     { expect_bad_value --drag abc   -- cannon "${OUTS[@]}"; }
case_bad_cannon_drag_empty()    { expect_bad_value --drag ""    -- cannon "${OUTS[@]}"; }
case_bad_cannon_drag_nan()      { expect_bad_value --drag nan   -- cannon "${OUTS[@]}"; }
case_bad_cannon_drag_inf()      { expect_bad_value --drag inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_drag_ninf()     { expect_bad_value --drag -inf  -- cannon "${OUTS[@]}"; }
case_bad_cannon_drag_neg()      { expect_bad_value --drag -1    -- cannon "${OUTS[@]}"; }
case_bad_cannon_drag_huge()     { expect_bad_value --drag 1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_drag_overflow() { expect_bad_value --drag 1e999 -- cannon "${OUTS[@]}"; }

# cannon --gravity: a positive number.
case_bad_cannon_gravity_text()     { expect_bad_value --gravity abc   -- cannon "${OUTS[@]}"; }
case_bad_cannon_gravity_empty()    { expect_bad_value --gravity ""    -- cannon "${OUTS[@]}"; }
case_bad_cannon_gravity_nan()      { expect_bad_value --gravity nan   -- cannon "${OUTS[@]}"; }
case_bad_cannon_gravity_inf()      { expect_bad_value --gravity inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_gravity_ninf()     { expect_bad_value --gravity -inf  -- cannon "${OUTS[@]}"; }
case_bad_cannon_gravity_neg()      { expect_bad_value --gravity -1    -- cannon "${OUTS[@]}"; }
case_bad_cannon_gravity_zero()     { expect_bad_value --gravity 0     -- cannon "${OUTS[@]}"; }
case_bad_cannon_gravity_huge()     { expect_bad_value --gravity 1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_gravity_overflow() { expect_bad_value --gravity 1e999 -- cannon "${OUTS[@]}"; }

# cannon --hit-radius: a number >= 0.
case_bad_cannon_hit_radius_text()     { expect_bad_value --hit-radius abc   -- cannon --target 100,0 "${OUTS[@]}"; }
case_bad_cannon_hit_radius_empty()    { expect_bad_value --hit-radius ""    -- cannon --target 100,0 "${OUTS[@]}"; }
case_bad_cannon_hit_radius_nan()      { expect_bad_value --hit-radius nan   -- cannon --target 100,0 "${OUTS[@]}"; }
case_bad_cannon_hit_radius_inf()      { expect_bad_value --hit-radius inf   -- cannon --target 100,0 "${OUTS[@]}"; }
case_bad_cannon_hit_radius_ninf()     { expect_bad_value --hit-radius -inf  -- cannon --target 100,0 "${OUTS[@]}"; }
case_bad_cannon_hit_radius_neg()      { expect_bad_value --hit-radius -1    -- cannon --target 100,0 "${OUTS[@]}"; }
case_bad_cannon_hit_radius_huge()     { expect_bad_value --hit-radius 1e300 -- cannon --target 100,0 "${OUTS[@]}"; }
case_bad_cannon_hit_radius_overflow() { expect_bad_value --hit-radius 1e999 -- cannon --target 100,0 "${OUTS[@]}"; }

# cannon --dt: a positive number.
case_bad_cannon_dt_text()     { expect_bad_value --dt abc   -- cannon "${OUTS[@]}"; }
case_bad_cannon_dt_empty()    { expect_bad_value --dt ""    -- cannon "${OUTS[@]}"; }
case_bad_cannon_dt_nan()      { expect_bad_value --dt nan   -- cannon "${OUTS[@]}"; }
case_bad_cannon_dt_inf()      { expect_bad_value --dt inf   -- cannon "${OUTS[@]}"; }
case_bad_cannon_dt_ninf()     { expect_bad_value --dt -inf  -- cannon "${OUTS[@]}"; }
case_bad_cannon_dt_neg()      { expect_bad_value --dt -1    -- cannon "${OUTS[@]}"; }
case_bad_cannon_dt_zero()     { expect_bad_value --dt 0     -- cannon "${OUTS[@]}"; }
case_bad_cannon_dt_huge()     { expect_bad_value --dt 1e300 -- cannon "${OUTS[@]}"; }
case_bad_cannon_dt_overflow() { expect_bad_value --dt 1e999 -- cannon "${OUTS[@]}"; }

# cannon --every: a whole number >= 1.
case_bad_cannon_every_text()  { expect_bad_value --every abc                  -- cannon "${OUTS[@]}"; }
case_bad_cannon_every_empty() { expect_bad_value --every ""                   -- cannon "${OUTS[@]}"; }
case_bad_cannon_every_neg()   { expect_bad_value --every -1                   -- cannon "${OUTS[@]}"; }
case_bad_cannon_every_zero()  { expect_bad_value --every 0                    -- cannon "${OUTS[@]}"; }
case_bad_cannon_every_huge()  { expect_bad_value --every 99999999999999999999 -- cannon "${OUTS[@]}"; }
case_bad_cannon_every_frac()  { expect_bad_value --every 1.5                  -- cannon "${OUTS[@]}"; }
case_bad_cannon_every_exp()   { expect_bad_value --every 1e3                  -- cannon "${OUTS[@]}"; }
case_bad_cannon_every_nan()   { expect_bad_value --every nan                  -- cannon "${OUTS[@]}"; }

# cannon --max-steps: a whole number >= 1.
case_bad_cannon_max_steps_text()  { expect_bad_value --max-steps abc                  -- cannon "${OUTS[@]}"; }
case_bad_cannon_max_steps_empty() { expect_bad_value --max-steps ""                   -- cannon "${OUTS[@]}"; }
case_bad_cannon_max_steps_neg()   { expect_bad_value --max-steps -1                   -- cannon "${OUTS[@]}"; }
case_bad_cannon_max_steps_zero()  { expect_bad_value --max-steps 0                    -- cannon "${OUTS[@]}"; }
case_bad_cannon_max_steps_huge()  { expect_bad_value --max-steps 99999999999999999999 -- cannon "${OUTS[@]}"; }
case_bad_cannon_max_steps_frac()  { expect_bad_value --max-steps 1.5                  -- cannon "${OUTS[@]}"; }
case_bad_cannon_max_steps_exp()   { expect_bad_value --max-steps 1e3                  -- cannon "${OUTS[@]}"; }
case_bad_cannon_max_steps_nan()   { expect_bad_value --max-steps nan                  -- cannon "${OUTS[@]}"; }

# spring --mass: a positive number.
case_bad_spring_mass_text()     { expect_bad_value --mass abc   -- spring "${OUTS[@]}"; }
case_bad_spring_mass_empty()    { expect_bad_value --mass ""    -- spring "${OUTS[@]}"; }
case_bad_spring_mass_nan()      { expect_bad_value --mass nan   -- spring "${OUTS[@]}"; }
case_bad_spring_mass_inf()      { expect_bad_value --mass inf   -- spring "${OUTS[@]}"; }
case_bad_spring_mass_ninf()     { expect_bad_value --mass -inf  -- spring "${OUTS[@]}"; }
case_bad_spring_mass_neg()      { expect_bad_value --mass -1    -- spring "${OUTS[@]}"; }
case_bad_spring_mass_zero()     { expect_bad_value --mass 0     -- spring "${OUTS[@]}"; }
case_bad_spring_mass_huge()     { expect_bad_value --mass 1e300 -- spring "${OUTS[@]}"; }
case_bad_spring_mass_overflow() { expect_bad_value --mass 1e999 -- spring "${OUTS[@]}"; }

# spring --k: a positive number.
case_bad_spring_k_text()     { expect_bad_value --k abc   -- spring "${OUTS[@]}"; }
case_bad_spring_k_empty()    { expect_bad_value --k ""    -- spring "${OUTS[@]}"; }
case_bad_spring_k_nan()      { expect_bad_value --k nan   -- spring "${OUTS[@]}"; }
case_bad_spring_k_inf()      { expect_bad_value --k inf   -- spring "${OUTS[@]}"; }
case_bad_spring_k_ninf()     { expect_bad_value --k -inf  -- spring "${OUTS[@]}"; }
case_bad_spring_k_neg()      { expect_bad_value --k -1    -- spring "${OUTS[@]}"; }
case_bad_spring_k_zero()     { expect_bad_value --k 0     -- spring "${OUTS[@]}"; }
case_bad_spring_k_huge()     { expect_bad_value --k 1e300 -- spring "${OUTS[@]}"; }
case_bad_spring_k_overflow() { expect_bad_value --k 1e999 -- spring "${OUTS[@]}"; }

# spring --damping: a number >= 0.
case_bad_spring_damping_text()     { expect_bad_value --damping abc   -- spring "${OUTS[@]}"; }
case_bad_spring_damping_empty()    { expect_bad_value --damping ""    -- spring "${OUTS[@]}"; }
case_bad_spring_damping_nan()      { expect_bad_value --damping nan   -- spring "${OUTS[@]}"; }
case_bad_spring_damping_inf()      { expect_bad_value --damping inf   -- spring "${OUTS[@]}"; }
case_bad_spring_damping_ninf()     { expect_bad_value --damping -inf  -- spring "${OUTS[@]}"; }
case_bad_spring_damping_neg()      { expect_bad_value --damping -1    -- spring "${OUTS[@]}"; }
case_bad_spring_damping_huge()     { expect_bad_value --damping 1e300 -- spring "${OUTS[@]}"; }
case_bad_spring_damping_overflow() { expect_bad_value --damping 1e999 -- spring "${OUTS[@]}"; }

# spring --gravity: a number >= 0.
case_bad_spring_gravity_text()     { expect_bad_value --gravity abc   -- spring "${OUTS[@]}"; }
case_bad_spring_gravity_empty()    { expect_bad_value --gravity ""    -- spring "${OUTS[@]}"; }
case_bad_spring_gravity_nan()      { expect_bad_value --gravity nan   -- spring "${OUTS[@]}"; }
case_bad_spring_gravity_inf()      { expect_bad_value --gravity inf   -- spring "${OUTS[@]}"; }
case_bad_spring_gravity_ninf()     { expect_bad_value --gravity -inf  -- spring "${OUTS[@]}"; }
case_bad_spring_gravity_neg()      { expect_bad_value --gravity -1    -- spring "${OUTS[@]}"; }
case_bad_spring_gravity_huge()     { expect_bad_value --gravity 1e300 -- spring "${OUTS[@]}"; }
case_bad_spring_gravity_overflow() { expect_bad_value --gravity 1e999 -- spring "${OUTS[@]}"; }

# spring --y0: a number of either sign.
case_bad_spring_y0_text()     { expect_bad_value --y0 abc    -- spring "${OUTS[@]}"; }
case_bad_spring_y0_empty()    { expect_bad_value --y0 ""     -- spring "${OUTS[@]}"; }
case_bad_spring_y0_nan()      { expect_bad_value --y0 nan    -- spring "${OUTS[@]}"; }
case_bad_spring_y0_inf()      { expect_bad_value --y0 inf    -- spring "${OUTS[@]}"; }
case_bad_spring_y0_ninf()     { expect_bad_value --y0 -inf   -- spring "${OUTS[@]}"; }
case_bad_spring_y0_huge()     { expect_bad_value --y0 1e300  -- spring "${OUTS[@]}"; }
case_bad_spring_y0_nhuge()    { expect_bad_value --y0 -1e300 -- spring "${OUTS[@]}"; }
case_bad_spring_y0_overflow() { expect_bad_value --y0 1e999  -- spring "${OUTS[@]}"; }

# spring --v0: a number of either sign.
case_bad_spring_v0_text()     { expect_bad_value --v0 abc    -- spring "${OUTS[@]}"; }
case_bad_spring_v0_empty()    { expect_bad_value --v0 ""     -- spring "${OUTS[@]}"; }
case_bad_spring_v0_nan()      { expect_bad_value --v0 nan    -- spring "${OUTS[@]}"; }
case_bad_spring_v0_inf()      { expect_bad_value --v0 inf    -- spring "${OUTS[@]}"; }
case_bad_spring_v0_ninf()     { expect_bad_value --v0 -inf   -- spring "${OUTS[@]}"; }
case_bad_spring_v0_huge()     { expect_bad_value --v0 1e300  -- spring "${OUTS[@]}"; }
case_bad_spring_v0_nhuge()    { expect_bad_value --v0 -1e300 -- spring "${OUTS[@]}"; }
case_bad_spring_v0_overflow() { expect_bad_value --v0 1e999  -- spring "${OUTS[@]}"; }

# spring --duration: a positive number.
case_bad_spring_duration_text()     { expect_bad_value --duration abc   -- spring "${OUTS[@]}"; }
case_bad_spring_duration_empty()    { expect_bad_value --duration ""    -- spring "${OUTS[@]}"; }
case_bad_spring_duration_nan()      { expect_bad_value --duration nan   -- spring "${OUTS[@]}"; }
case_bad_spring_duration_inf()      { expect_bad_value --duration inf   -- spring "${OUTS[@]}"; }
case_bad_spring_duration_ninf()     { expect_bad_value --duration -inf  -- spring "${OUTS[@]}"; }
case_bad_spring_duration_neg()      { expect_bad_value --duration -1    -- spring "${OUTS[@]}"; }
case_bad_spring_duration_zero()     { expect_bad_value --duration 0     -- spring "${OUTS[@]}"; }
case_bad_spring_duration_huge()     { expect_bad_value --duration 1e300 -- spring "${OUTS[@]}"; }
case_bad_spring_duration_overflow() { expect_bad_value --duration 1e999 -- spring "${OUTS[@]}"; }

# spring --dt: a positive number.
case_bad_spring_dt_text()     { expect_bad_value --dt abc   -- spring "${OUTS[@]}"; }
case_bad_spring_dt_empty()    { expect_bad_value --dt ""    -- spring "${OUTS[@]}"; }
case_bad_spring_dt_nan()      { expect_bad_value --dt nan   -- spring "${OUTS[@]}"; }
case_bad_spring_dt_inf()      { expect_bad_value --dt inf   -- spring "${OUTS[@]}"; }
case_bad_spring_dt_ninf()     { expect_bad_value --dt -inf  -- spring "${OUTS[@]}"; }
case_bad_spring_dt_neg()      { expect_bad_value --dt -1    -- spring "${OUTS[@]}"; }
case_bad_spring_dt_zero()     { expect_bad_value --dt 0     -- spring "${OUTS[@]}"; }
case_bad_spring_dt_huge()     { expect_bad_value --dt 1e300 -- spring "${OUTS[@]}"; }
case_bad_spring_dt_overflow() { expect_bad_value --dt 1e999 -- spring "${OUTS[@]}"; }

# spring --every: a whole number >= 1.
case_bad_spring_every_text()  { expect_bad_value --every abc                  -- spring "${OUTS[@]}"; }
case_bad_spring_every_empty() { expect_bad_value --every ""                   -- spring "${OUTS[@]}"; }
case_bad_spring_every_neg()   { expect_bad_value --every -1                   -- spring "${OUTS[@]}"; }
case_bad_spring_every_zero()  { expect_bad_value --every 0                    -- spring "${OUTS[@]}"; }
case_bad_spring_every_huge()  { expect_bad_value --every 99999999999999999999 -- spring "${OUTS[@]}"; }
case_bad_spring_every_frac()  { expect_bad_value --every 1.5                  -- spring "${OUTS[@]}"; }
case_bad_spring_every_exp()   { expect_bad_value --every 1e3                  -- spring "${OUTS[@]}"; }
case_bad_spring_every_nan()   { expect_bad_value --every nan                  -- spring "${OUTS[@]}"; }

# spring --max-steps: a whole number >= 1.
case_bad_spring_max_steps_text()  { expect_bad_value --max-steps abc                  -- spring "${OUTS[@]}"; }
case_bad_spring_max_steps_empty() { expect_bad_value --max-steps ""                   -- spring "${OUTS[@]}"; }
case_bad_spring_max_steps_neg()   { expect_bad_value --max-steps -1                   -- spring "${OUTS[@]}"; }
case_bad_spring_max_steps_zero()  { expect_bad_value --max-steps 0                    -- spring "${OUTS[@]}"; }
case_bad_spring_max_steps_huge()  { expect_bad_value --max-steps 99999999999999999999 -- spring "${OUTS[@]}"; }
case_bad_spring_max_steps_frac()  { expect_bad_value --max-steps 1.5                  -- spring "${OUTS[@]}"; }
case_bad_spring_max_steps_exp()   { expect_bad_value --max-steps 1e3                  -- spring "${OUTS[@]}"; }
case_bad_spring_max_steps_nan()   { expect_bad_value --max-steps nan                  -- spring "${OUTS[@]}"; }

# aim --dt: a positive number.
case_bad_aim_dt_text()     { expect_bad_value --dt abc   -- aim --target 100,0 -o out.csv; }
case_bad_aim_dt_empty()    { expect_bad_value --dt ""    -- aim --target 100,0 -o out.csv; }
case_bad_aim_dt_nan()      { expect_bad_value --dt nan   -- aim --target 100,0 -o out.csv; }
case_bad_aim_dt_inf()      { expect_bad_value --dt inf   -- aim --target 100,0 -o out.csv; }
case_bad_aim_dt_ninf()     { expect_bad_value --dt -inf  -- aim --target 100,0 -o out.csv; }
case_bad_aim_dt_neg()      { expect_bad_value --dt -1    -- aim --target 100,0 -o out.csv; }
case_bad_aim_dt_zero()     { expect_bad_value --dt 0     -- aim --target 100,0 -o out.csv; }
case_bad_aim_dt_huge()     { expect_bad_value --dt 1e300 -- aim --target 100,0 -o out.csv; }
case_bad_aim_dt_overflow() { expect_bad_value --dt 1e999 -- aim --target 100,0 -o out.csv; }

# aim --max-steps: a whole number >= 1.
case_bad_aim_max_steps_text()  { expect_bad_value --max-steps abc                  -- aim --target 100,0 -o out.csv; }
case_bad_aim_max_steps_empty() { expect_bad_value --max-steps ""                   -- aim --target 100,0 -o out.csv; }
case_bad_aim_max_steps_neg()   { expect_bad_value --max-steps -1                   -- aim --target 100,0 -o out.csv; }
case_bad_aim_max_steps_zero()  { expect_bad_value --max-steps 0                    -- aim --target 100,0 -o out.csv; }
case_bad_aim_max_steps_huge()  { expect_bad_value --max-steps 99999999999999999999 -- aim --target 100,0 -o out.csv; }
case_bad_aim_max_steps_frac()  { expect_bad_value --max-steps 1.5                  -- aim --target 100,0 -o out.csv; }
case_bad_aim_max_steps_exp()   { expect_bad_value --max-steps 1e3                  -- aim --target 100,0 -o out.csv; }
case_bad_aim_max_steps_nan()   { expect_bad_value --max-steps nan                  -- aim --target 100,0 -o out.csv; }

# aim --mass: a positive number.
case_bad_aim_mass_text()     { expect_bad_value --mass abc   -- aim --target 100,0 -o out.csv; }
case_bad_aim_mass_empty()    { expect_bad_value --mass ""    -- aim --target 100,0 -o out.csv; }
case_bad_aim_mass_nan()      { expect_bad_value --mass nan   -- aim --target 100,0 -o out.csv; }
case_bad_aim_mass_inf()      { expect_bad_value --mass inf   -- aim --target 100,0 -o out.csv; }
case_bad_aim_mass_ninf()     { expect_bad_value --mass -inf  -- aim --target 100,0 -o out.csv; }
case_bad_aim_mass_neg()      { expect_bad_value --mass -1    -- aim --target 100,0 -o out.csv; }
case_bad_aim_mass_zero()     { expect_bad_value --mass 0     -- aim --target 100,0 -o out.csv; }
case_bad_aim_mass_huge()     { expect_bad_value --mass 1e300 -- aim --target 100,0 -o out.csv; }
case_bad_aim_mass_overflow() { expect_bad_value --mass 1e999 -- aim --target 100,0 -o out.csv; }

# sweep cannon --max-steps: a whole number >= 1.
case_bad_sweep_max_steps_text()  { expect_bad_value --max-steps abc                  -- sweep cannon -o out.csv; }
case_bad_sweep_max_steps_empty() { expect_bad_value --max-steps ""                   -- sweep cannon -o out.csv; }
case_bad_sweep_max_steps_neg()   { expect_bad_value --max-steps -1                   -- sweep cannon -o out.csv; }
case_bad_sweep_max_steps_zero()  { expect_bad_value --max-steps 0                    -- sweep cannon -o out.csv; }
case_bad_sweep_max_steps_huge()  { expect_bad_value --max-steps 99999999999999999999 -- sweep cannon -o out.csv; }
case_bad_sweep_max_steps_frac()  { expect_bad_value --max-steps 1.5                  -- sweep cannon -o out.csv; }
case_bad_sweep_max_steps_exp()   { expect_bad_value --max-steps 1e3                  -- sweep cannon -o out.csv; }
case_bad_sweep_max_steps_nan()   { expect_bad_value --max-steps nan                  -- sweep cannon -o out.csv; }

# sweep spring --k: a positive number.
case_bad_sweep_spring_k_text()     { expect_bad_value --k abc   -- sweep spring -o out.csv; }
case_bad_sweep_spring_k_empty()    { expect_bad_value --k ""    -- sweep spring -o out.csv; }
case_bad_sweep_spring_k_nan()      { expect_bad_value --k nan   -- sweep spring -o out.csv; }
case_bad_sweep_spring_k_inf()      { expect_bad_value --k inf   -- sweep spring -o out.csv; }
case_bad_sweep_spring_k_ninf()     { expect_bad_value --k -inf  -- sweep spring -o out.csv; }
case_bad_sweep_spring_k_neg()      { expect_bad_value --k -1    -- sweep spring -o out.csv; }
case_bad_sweep_spring_k_zero()     { expect_bad_value --k 0     -- sweep spring -o out.csv; }
case_bad_sweep_spring_k_huge()     { expect_bad_value --k 1e300 -- sweep spring -o out.csv; }
case_bad_sweep_spring_k_overflow() { expect_bad_value --k 1e999 -- sweep spring -o out.csv; }

# order spring --max-steps: a whole number >= 1.
case_bad_order_max_steps_text()  { expect_bad_value --max-steps abc                  -- order spring -o out.csv; }
case_bad_order_max_steps_empty() { expect_bad_value --max-steps ""                   -- order spring -o out.csv; }
case_bad_order_max_steps_neg()   { expect_bad_value --max-steps -1                   -- order spring -o out.csv; }
case_bad_order_max_steps_zero()  { expect_bad_value --max-steps 0                    -- order spring -o out.csv; }
case_bad_order_max_steps_huge()  { expect_bad_value --max-steps 99999999999999999999 -- order spring -o out.csv; }
case_bad_order_max_steps_frac()  { expect_bad_value --max-steps 1.5                  -- order spring -o out.csv; }
case_bad_order_max_steps_exp()   { expect_bad_value --max-steps 1e3                  -- order spring -o out.csv; }
case_bad_order_max_steps_nan()   { expect_bad_value --max-steps nan                  -- order spring -o out.csv; }

# timing cannon --steps: a whole number >= 1.
case_bad_timing_steps_text()  { expect_bad_value --steps abc                  -- timing cannon -o out.csv; }
case_bad_timing_steps_empty() { expect_bad_value --steps ""                   -- timing cannon -o out.csv; }
case_bad_timing_steps_neg()   { expect_bad_value --steps -1                   -- timing cannon -o out.csv; }
case_bad_timing_steps_zero()  { expect_bad_value --steps 0                    -- timing cannon -o out.csv; }
# (bad_timing_steps_huge, further down, is a value just over the maximum.)
case_bad_timing_steps_huge_20_digits() { expect_bad_value --steps 99999999999999999999 -- timing cannon -o out.csv; }
case_bad_timing_steps_frac()  { expect_bad_value --steps 1.5                  -- timing cannon -o out.csv; }
case_bad_timing_steps_exp()   { expect_bad_value --steps 1e3                  -- timing cannon -o out.csv; }
case_bad_timing_steps_nan()   { expect_bad_value --steps nan                  -- timing cannon -o out.csv; }

# timing spring --min-time-ms: a positive number.
case_bad_timing_min_time_ms_text()     { expect_bad_value --min-time-ms abc   -- timing spring -o out.csv; }
case_bad_timing_min_time_ms_empty()    { expect_bad_value --min-time-ms ""    -- timing spring -o out.csv; }
case_bad_timing_min_time_ms_nan()      { expect_bad_value --min-time-ms nan   -- timing spring -o out.csv; }
case_bad_timing_min_time_ms_inf()      { expect_bad_value --min-time-ms inf   -- timing spring -o out.csv; }
case_bad_timing_min_time_ms_ninf()     { expect_bad_value --min-time-ms -inf  -- timing spring -o out.csv; }
case_bad_timing_min_time_ms_neg()      { expect_bad_value --min-time-ms -1    -- timing spring -o out.csv; }
case_bad_timing_min_time_ms_zero()     { expect_bad_value --min-time-ms 0     -- timing spring -o out.csv; }
# (bad_timing_min_time_ms_huge, further down, is a value just over the maximum.)
case_bad_timing_min_time_ms_huge_1e300() { expect_bad_value --min-time-ms 1e300 -- timing spring -o out.csv; }
case_bad_timing_min_time_ms_overflow() { expect_bad_value --min-time-ms 1e999 -- timing spring -o out.csv; }

# stability cannon --drag: a number >= 0.
case_bad_stability_drag_text()     { expect_bad_value --drag abc   -- stability cannon -o out.csv; }
case_bad_stability_drag_empty()    { expect_bad_value --drag ""    -- stability cannon -o out.csv; }
case_bad_stability_drag_nan()      { expect_bad_value --drag nan   -- stability cannon -o out.csv; }
case_bad_stability_drag_inf()      { expect_bad_value --drag inf   -- stability cannon -o out.csv; }
case_bad_stability_drag_ninf()     { expect_bad_value --drag -inf  -- stability cannon -o out.csv; }
case_bad_stability_drag_neg()      { expect_bad_value --drag -1    -- stability cannon -o out.csv; }
case_bad_stability_drag_huge()     { expect_bad_value --drag 1e300 -- stability cannon -o out.csv; }
case_bad_stability_drag_overflow() { expect_bad_value --drag 1e999 -- stability cannon -o out.csv; }

# ---------------------------------------------------------------------------------------------------------
# A few spellings the sets above miss.
case_bad_dt_nan_upper() { expect_usage_error --dt NaN -- cannon --dt NaN "${OUTS[@]}"; }
case_bad_dt_infinity() { expect_usage_error --dt Infinity -- spring --dt Infinity "${OUTS[@]}"; }
case_bad_dt_hex() { expect_usage_error --dt 0x1p-4 -- spring --dt 0x1p-4 "${OUTS[@]}"; }
case_bad_dt_trailing_unit() { expect_usage_error --dt 0.01s -- cannon --dt 0.01s "${OUTS[@]}"; }
case_bad_dt_space() { expect_usage_error --dt "' 0.01'" -- cannon --dt " 0.01" "${OUTS[@]}"; }
case_bad_elevation_91() { expect_usage_error --elevation 91 -- cannon --elevation 91 "${OUTS[@]}"; }
case_bad_mass_missing_value() { expect_usage_error --mass -- cannon "${OUTS[@]}" --mass; }
case_bad_mass_twice() { expect_usage_error --mass -- cannon --mass 1 --mass 2 "${OUTS[@]}"; }
case_bad_timing_min_time_ms_huge() { expect_usage_error --min-time-ms 1e6 -- timing cannon --min-time-ms 1e6 -o out.csv; }
case_bad_timing_steps_over_max_steps() { expect_usage_error --steps 1000 --max-steps -- timing cannon --steps 1000 --max-steps 10 -o out.csv; }
case_bad_timing_steps_huge() { expect_usage_error --steps 200000000 -- timing cannon --steps 200000000 -o out.csv; }

# ---------------------------------------------------------------------------------------------------------
# Steps against the run: longer than it, or more of them than --max-steps.
case_bad_spring_dt_longer_than_duration() { expect_usage_error --dt 30 "--duration 20" -- spring --dt 30 "${OUTS[@]}"; }
case_bad_cannon_dt_longer_than_flight() { expect_usage_error --dt 5 flight -- cannon --dt 5 "${OUTS[@]}"; }
case_bad_aim_dt_longer_than_flight() { expect_usage_error --dt 5 flight -- aim --target 100,0 --dt 5 -o out.csv; }
case_bad_max_steps_cannon() { expect_usage_error --max-steps 10 -- cannon --max-steps 10 "${OUTS[@]}"; }
case_bad_max_steps_spring() { expect_usage_error --max-steps 10 -- spring --max-steps 10 "${OUTS[@]}"; }
case_bad_max_steps_default() { expect_usage_error --max-steps 1000000000 -- spring --dt 1e-9 "${OUTS[@]}"; }
# (A sweep keeps such a step as a refused row: grid_test.sh.)
case_bad_max_steps_order() { expect_usage_error --max-steps 100 -- order cannon --dt 0.001,0.01 --max-steps 100 -o out.csv; }
case_bad_max_steps_aim() { expect_usage_error --max-steps 100 -- aim --target 100,0 --dt 0.001 --max-steps 100 -o out.csv; }

harness_main "$@"
