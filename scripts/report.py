"""The Python half of scripts/report: the dt*lambda points of the stability-region plots, and report.md.

scripts/report runs it from the repository root (it reads scenarios/*.toml and runs build/odesim --version)
once the CSVs are in OUT/csv/ (OUT is build/report); standard library only (tomllib: Python 3.11 or later).
    python3 scripts/report.py OUT points           # OUT/csv/points_{spring,cannon}.{csv,note}, for gnuplot,
                                                   # from OUT/csv/stability_{spring_5kg,cannon_default}.csv
    python3 scripts/report.py OUT markdown [START] # OUT/report.md from OUT/csv/ (commands.tsv and the
                                                   # tables' CSVs) and OUT/png/; START (date +%s.%N when the
                                                   # report began) adds the time it took
"""
import csv, math, cmath, sys, tomllib, os, collections

out, mode = sys.argv[1], sys.argv[2]
csvdir = os.path.join(out, 'csv')

def rows(name):
    with open(os.path.join(csvdir, name), newline='') as f:
        return list(csv.DictReader(f))

def num(s):
    try:
        return float(s)
    except (TypeError, ValueError):
        return None

def g3(s, dash='—'):
    v = num(s) if not isinstance(s, float) else s
    if v is None:
        return dash
    if v == 0:
        return '0'
    return f'{v:.3g}'

def scene(path, section):
    with open(path, 'rb') as f:
        return tomllib.load(f)[section]

def stab(name):
    return {r['method']: r for r in rows(name)}

if mode == 'points':
    # z = dt * lambda for the scenes' eigenvalues; label positions staggered so that none overlap
    def write(name, pts, note):
        with open(os.path.join(csvdir, name), 'w', newline='') as f:
            w = csv.writer(f)
            w.writerow(['re', 'im', 'label', 'label_re', 'label_im'])
            for p in pts:
                w.writerow(p)
        with open(os.path.join(csvdir, name.replace('.csv', '.note')), 'w') as f:
            f.write(note)

    # spring, undamped 5 kg / 15 N/m: lambda = roots of l^2 + (c/m) l + k/m
    sp = scene('scenarios/spring-5kg.toml', 'spring')
    m, k, c = sp['mass'], sp['k'], sp.get('damping', 0)
    disc = cmath.sqrt((c / m) ** 2 - 4 * k / m)
    lams = [(-c / m + disc) / 2, (-c / m - disc) / 2]
    st = stab('stability_spring_5kg.csv')
    marks = [('euler dt 0.5 s (seed blow-up)', 0.5),
             ('midpoint dt 0.71 s (seed blow-up)', 0.71),
             ('rk4 dt 0.73 s (seed blow-up)', 0.73),
             (f"rk4 dt {g3(st['rk4']['measured_dt_max_s'])} s (measured limit)", num(st['rk4']['measured_dt_max_s']))]
    pts, last = [], -1e9
    for label, dt in sorted(marks, key=lambda x: x[1]):
        for lam in lams:
            z = lam * dt
            if z.imag >= 0:
                ly = max(z.imag - 0.25, last + 0.42)
                last = ly
                pts.append([f'{z.real:.6g}', f'{z.imag:.6g}', label, f'{z.real + 0.35:.6g}', f'{ly:.6g}'])
            else:
                pts.append([f'{z.real:.6g}', f'{z.imag:.6g}', '', '', ''])
    w = abs(lams[0])
    note = (f'Spring m = {m:g} kg, k = {k:g} N/m, c = {c:g} kg/s: lambda = {lams[0].real:.4g} +- {abs(lams[0].imag):.4g}i 1/s, '
            f'z = dt*lambda.|Euler and midpoint are unstable for every dt on the imaginary axis. '
            f'symplectic-euler and verlet have no R(z): they are stable for {w:.4g}*dt <= 2.')
    write('points_spring.csv', pts, note)

    # cannon, drag 50 kg/s on 2 kg: lambda = 0 (position, gravity) and -drag/mass (velocity)
    cn = scene('scenarios/cannon-default.toml', 'cannon')
    lam = -cn['drag'] / cn['mass']
    st = stab('stability_cannon_default.csv')
    e, r4 = num(st['euler']['measured_dt_max_s']), num(st['rk4']['measured_dt_max_s'])
    marks = [(f'rk4 dt {g3(r4)} s (measured limit)', lam * r4),
             (f'euler/midpoint/heun dt {g3(e)} s (measured limit)', lam * e),
             ('dt 0.05 s (trajectory plot)', lam * 0.05),
             ('lambda = 0: z = 0 at any dt', 0.0)]
    pts = []
    n = len(marks)
    for i, (label, z) in enumerate(sorted(marks, key=lambda x: x[1])):
        pts.append([f'{z:.6g}', '0', label, f'{z - 0.15:.6g}', f'{0.7 + 0.5 * (n - 1 - i):.6g}'])
    seed = ', '.join(f'{dt:g} s: z = {lam * dt:g}' for dt in (2, 3.3, 4))
    note = (f'Cannon drag {cn["drag"]:g} kg/s, mass {cn["mass"]:g} kg: lambda = 0 and -drag/mass = {lam:g} 1/s, z = dt*lambda.|'
            f'The seed blow-up steps are far off this scale: {seed}.')
    write('points_cannon.csv', pts, note)
    sys.exit(0)

# ---- report.md -------------------------------------------------------------------------------------
cmds = collections.OrderedDict()
with open(os.path.join(csvdir, 'commands.tsv')) as f:
    for line in f:
        key, cmd = line.rstrip('\n').split('\t', 1)
        cmds.setdefault(key, []).append(cmd)

def cmd(key, every=False):
    c = cmds[key]
    return '\n'.join(c) if every else c[0]

def block(text):
    return '```sh\n' + text + '\n```\n'

md = []
def p(s=''):
    md.append(s)

def table(header, body):
    p('| ' + ' | '.join(header) + ' |')
    p('|' + '|'.join('---' for _ in header) + '|')
    for r in body:
        p('| ' + ' | '.join(r) + ' |')
    p()

def by(name, *keys):
    d = {}
    for r in rows(name):
        d[tuple(r[k] if k in ('method', 'norm') else round(float(r[k]), 9) for k in keys)] = r
    return d

import time
elapsed = time.time() - float(sys.argv[3]) if len(sys.argv) > 3 else None
version = os.popen('build/odesim --version').read().strip()
p('# odesim: the seed report re-measured')
p()
p(f'Generated by `scripts/report` ({version}). Every command below was run from the repository root; its CSV '
  f'output is in `build/report/csv/`. Numbers are rounded to 3 significant digits. Definitions (errors, '
  f'`mean_rel_error_pct`, timing) are those of README.md. The seed report is the Unity/Matlab study '
  f'"ODE\'s & Particle Dynamics" (2019).')
p()
p('The seed implemented three methods: "Back Euler" (v first, then x with the new v: our `symplectic-euler`), '
  'Midpoint and RK4, and calls the first one "Euler" in its tables. Both of our Euler variants are listed '
  'next to the seed\'s "Euler" column.')
p()

# Table 1 -------------------------------------------------------------------------------------------
seed1 = {'euler': (0.012, 0.2, 1.2), 'symplectic-euler': (0.012, 0.2, 1.2),
         'midpoint': (0.009, 0.042, 0.42), 'rk4': (0.007, 0.03, 0.07)}
dts = (0.01, 0.05, 0.1)
d = by('table1_cannon_accuracy.csv', 'method', 'dt_s')
p('## Seed Table 1: cannon accuracy, drag-free')
p()
p('`mean_rel_error_pct` = mean over n >= 1 of |p_n - p(t_n)| / |p(t_n)| x 100 until the ground impact; '
  '2 kg ball, 2 kg powder, 45 deg, no air friction (`scenarios/cannon-drag-free.toml`).')
p()
p(block(cmd('table1')))
hdr = ['method'] + [x for dt in dts for x in (f'dt {dt:g} s', 'seed')]
body = []
for m, s in seed1.items():
    r = [f'`{m}`']
    for dt, sv in zip(dts, s):
        r += [g3(d[(m, dt)]['mean_rel_error_pct']), f'{sv:g}' + (' *' if m in ('euler', 'symplectic-euler') else '')]
    body.append(r)
table(hdr, body)
p('\\* the seed\'s "Euler" column, which by its formulas is the semi-implicit (symplectic) Euler. Drag-free, '
  'the trajectory is a parabola, which every method of order >= 2 integrates exactly: our midpoint and RK4 '
  'errors are round-off, where the seed reports 0.007 to 0.42 %.')
p()

# Table 3 -------------------------------------------------------------------------------------------
seed3 = {'euler': (0.007, 0.01, 0.08), 'symplectic-euler': (0.007, 0.01, 0.08),
         'midpoint': (0.002, 0.004, 0.022), 'rk4': (0.0008, 0.002, 0.0105)}
d = by('table3_spring_accuracy.csv', 'method', 'dt_s')
p('## Seed Table 3: spring accuracy, m 5 kg, k 15 N/m, undamped')
p()
p('Spring: `mean_rel_error_pct` = mean over n >= 1 of |y_n - y(t_n)| / max_n |y(t_n)| x 100 over 20 s '
  '(y passes through 0, so the largest exact displacement is the scale). Also shown: `max_abs_error_m`.')
p()
p(block(cmd('table3')))
hdr = ['method'] + [x for dt in dts for x in (f'dt {dt:g} s', 'seed')] + [f'max error (m), dt {dt:g}' for dt in dts]
body = []
for m, s in seed3.items():
    r = [f'`{m}`']
    for dt, sv in zip(dts, s):
        r += [g3(d[(m, dt)]['mean_rel_error_pct']), f'{sv:g}' + (' *' if m in ('euler', 'symplectic-euler') else '')]
    r += [g3(d[(m, dt)]['max_abs_error_m']) for dt in dts]
    body.append(r)
table(hdr, body)
p('\\* the seed\'s "Euler" column (its semi-implicit Euler). The seed does not say over how long it averaged; '
  'we integrate 20 s (about 5.5 periods), and explicit Euler\'s error grows with every period.')
p()

# Tables 2 and 4 ------------------------------------------------------------------------------------
seed2 = {'euler': (7, 13, 18), 'symplectic-euler': (7, 13, 18), 'midpoint': (16, 27, 38), 'rk4': (28, 41, 57)}
seed4 = {'euler': (5, 11, 16), 'symplectic-euler': (5, 11, 16), 'midpoint': (12, 24, 35), 'rk4': (23, 43, 59)}
tdts = (0.02, 0.05, 0.5)
for key, name, seed, what in (('table2', 'table2_cannon_timing.csv', seed2, 'Seed Table 2: cannon, drag-free'),
                              ('table4', 'table4_spring_timing.csv', seed4, 'Seed Table 4: spring 5 kg / 15 N/m')):
    d = by(name, 'method', 'dt_s')
    p(f'## {what}: time for 500 steps (µs)')
    p()
    p('`median_us`: median wall time of 500 steps of the bare integration loop (no output, no error '
      'measurement), repeated for at least 20 ms and at least 10 times; `ns/step` is the same divided by 500.'
      + (' The cannon flies its 500 steps through the ground (at dt 0.5 s that is 250 s of flight), as in the '
         'seed\'s protocol.' if key == 'table2' else ''))
    p()
    p(block(cmd(key)))
    hdr = ['method'] + [x for dt in tdts for x in (f'dt {dt:g} s', 'seed')] + ['ns/step (dt 0.05)', 'repeats (dt 0.05)']
    body = []
    for m, s in seed.items():
        r = [f'`{m}`']
        for dt, sv in zip(tdts, s):
            r += [g3(d[(m, dt)]['median_us']), f'{sv:g}' + (' *' if m in ('euler', 'symplectic-euler') else '')]
        r += [g3(d[(m, 0.05)]['ns_per_step']), d[(m, 0.05)]['repeats']]
        body.append(r)
    table(hdr, body)
t2 = by('table2_cannon_timing.csv', 'method', 'dt_s')
ratio = lambda m: float(t2[(m, 0.05)]['median_us']) / float(t2[('euler', 0.05)]['median_us'])
p('\\* the seed\'s "Euler" column. Here the cost of 500 steps does not depend on dt; the seed\'s grows with dt '
  '(by 2-3x from 0.02 to 0.5 s), which the integration of a fixed number of steps does not explain. Absolute '
  'numbers depend on the machine (Unity/C# in 2019, optimised C++ here); relative to euler, midpoint costs '
  f"{ratio('midpoint'):.2g}x and rk4 {ratio('rk4'):.2g}x on the cannon (1, 2 and 4 acceleration evaluations "
  'per step; the seed: about 2x and 3-4x).')
p()

# Stability -----------------------------------------------------------------------------------------
p('## Stability: largest stable step')
p()
seedstab = {
    'stab_cannon': {'euler': 'fails at dt >= 2 *', 'symplectic-euler': 'fails at dt >= 2 *',
                    'midpoint': 'explodes at ~3.3', 'rk4': 'explodes at ~4'},
    'stab_spring5': {'euler': 'blows up at 0.5 *', 'symplectic-euler': 'blows up at 0.5 *',
                     'midpoint': 'blows up at 0.71', 'rk4': 'blows up at 0.73'},
    'stab_spring10': {},
}
def short_note(n):
    if n.startswith('grows at every step'):
        return 'grows at every dt; the measured figure shrinks as the horizon grows'
    if n.startswith('bounded at every step tried'):
        return 'bounded at every dt tried; measured = the largest tried'
    return n
crit = None
for key, name, what in (('stab_cannon', 'stability_cannon_default.csv', 'Cannon, drag 50 kg/s (`scenarios/cannon-default.toml`)'),
                        ('stab_spring5', 'stability_spring_5kg.csv', 'Spring 5 kg / 15 N/m (`scenarios/spring-5kg.toml`)'),
                        ('stab_spring10', 'stability_spring_10kg.csv', 'Spring 10 kg / 20 N/m (`scenarios/spring-10kg.toml`)')):
    rs = rows(name)
    crit = rs[0]['criterion']
    p(f'### {what}')
    p()
    p(block(cmd(key)))
    body = []
    for r in rs:
        body.append([f"`{r['method']}`", r['theory'], g3(r['theory_dt_max_s']), g3(r['measured_dt_max_s']),
                     g3(r['horizon_s']), seedstab[key].get(r['method'], '—'), short_note(r['note'])])
    table(['method', 'theory', 'theory_dt_max_s', 'measured_dt_max_s', 'horizon (s)', 'seed observation (dt, s)', 'note'], body)
p(f'Measured criterion: `{crit}`; the horizon is those 20000 steps. `theory` is `finite` (a step limit from '
  'R(z) or the amplification matrix on the scene\'s eigenvalues), `unconditional` or `none` (unstable at '
  'every dt: explicit Euler and midpoint on an undamped oscillator). \\* the seed\'s "Euler" (semi-implicit).')
p()
cn = rows('stability_cannon_default.csv')
cnd = {r['method']: r for r in cn}
cs = scene('scenarios/cannon-default.toml', 'cannon')
cmass, cdrag = cs['mass'], cs['drag']
vy0 = cs['powder'] * cs.get('force-per-kg', 10000) * cs.get('contact-time', 0.002) / cmass * math.sin(math.radians(cs['elevation']))
vy1 = vy0 * (1 - 0.05 * cdrag / cmass) - cs.get('gravity', 9.81) * 0.05
s5 = {r['method']: r for r in rows('stability_spring_5kg.csv')}
p('The seed\'s cannon figures (2, 3.3, 4 s) are far beyond every limit here: with drag 50 kg/s on 2 kg the '
  'velocity relaxes at 25 1/s, which limits the explicit methods to '
  f"{g3(cnd['euler']['theory_dt_max_s'])} s (euler, symplectic-euler, midpoint) and "
  f"{g3(cnd['rk4']['theory_dt_max_s'])} s (rk4); drag-free nothing limits the step at all (every eigenvalue "
  'is 0; `odesim stability cannon --config scenarios/cannon-drag-free.toml` reports every method as '
  '`unconditional`), so with these parameters the seed\'s cannon failures cannot be this instability. A '
  'different effect shows at much smaller steps: for dt above about m/b = '
  f"{cmass / cdrag:g} s the semi-implicit Euler\'s first velocity update overshoots through zero "
  f"(vy0·(1 - dt·b/m) - g·dt = {vy1:.3g} m/s at dt 0.05 s), its first position update then puts the ball "
  'below the ground and the flight ends at once: the symptom the seed describes as "the ball cannot even '
  'move out of the turret" (trajectory plot below).')
p()
p('For the 5 kg spring, all three seed blow-up steps (0.5, 0.71, 0.73 s) are below the theoretical limits of '
  f"the seed\'s Euler (semi-implicit, {g3(s5['symplectic-euler']['theory_dt_max_s'])} s) and RK4 "
  f"({g3(s5['rk4']['theory_dt_max_s'])} s, where RK4\'s region crosses the imaginary axis at 2.83i). "
  'Explicit Euler and midpoint are unstable at every step on an undamped oscillator: their measured '
  'figure is only where the slow growth passes the criterion within 20000 steps.')
p()

# Order ---------------------------------------------------------------------------------------------
p('## Convergence order')
p()
for key, name in (('order_cannon', 'order_cannon.csv'), ('order_spring', 'order_spring.csv')):
    p(block(cmd(key)))
    body = []
    for r in rows(name):
        rng = f"{g3(r['dt_lo_s'])} – {g3(r['dt_hi_s'])}" if r['dt_lo_s'] else '—'
        body.append([f"`{r['method']}`", r['norm'], r['declared_order'], g3(r['estimated_order']), rng,
                     (f"{float(r['r2']):.4f}" if r['r2'] else '—'), r['points'], r['note'] or ''])
    table(['method', 'norm', 'declared', 'estimated', 'dt range (s)', 'r²', 'points', 'note'], body)
p('Cannon `impact` norm: with drag the quantities x + vx·m/b and y + (vy + g·t)·m/b are constant along the '
  'exact solution and linear in the state, and every Runge-Kutta method (euler, midpoint, heun, rk4, '
  'backward-euler, trapezoid) keeps such invariants exactly. Once the velocity has relaxed to the terminal '
  'one (e^(-25 t), long before the landing at 1.48 s) their position is exact too, so their impact error is '
  'round-off at every step tried, hence "no asymptotic range" (see also the error-over-time plot). The '
  'partitioned symplectic-euler and verlet do not keep them and converge at orders 1 and 2.')
p()

# Plots ---------------------------------------------------------------------------------------------
p('## Plots')
p()
plots = [
    ('Work-precision, cannon (drag 50 kg/s), the built-in methods', 'workprecision_cannon.png', 'sweep_cannon'),
    ('Work-precision, spring 5 kg / 15 N/m, the built-in methods', 'workprecision_spring.png', 'sweep_spring'),
    ('Work-precision of the tableau library, cannon (drag 50 kg/s)', 'workprecision_library_cannon.png', 'sweep_library_cannon'),
    ('Work-precision of the tableau library, spring 5 kg / 15 N/m', 'workprecision_library_spring.png', 'sweep_library_spring'),
    ('Convergence, cannon, with reference slopes 1, 2, 4', 'convergence_cannon.png', 'sweep_cannon'),
    ('Convergence, spring, with reference slopes 1, 2, 4', 'convergence_spring.png', 'sweep_spring'),
    ('Stability regions with the spring\'s dt*lambda (seed blow-up steps, measured RK4 limit)', 'stability_region_spring.png', 'region'),
    ('Stability regions with the cannon\'s dt*lambda (drag 50 kg/s)', 'stability_region_cannon.png', 'region'),
    ('Measured stability maps of the built-in methods, with |R(z)| = 1', 'stability_map.png', 'map'),
    ('Measured stability maps of the tableau library, with |R(z)| = 1', 'stability_map_library.png', 'map_library'),
    ('Trajectories, cannon (drag 50 kg/s), dt 0.05 s', 'trajectory_cannon.png', 'traj_cannon'),
    ('Trajectories, spring 5 kg, dt 0.05 s', 'trajectory_spring.png', 'traj_spring'),
    ('Error over time, cannon (drag 50 kg/s), dt 0.01 s', 'error_cannon.png', 'err_cannon'),
    ('Error over time, spring 5 kg, dt 0.01 s', 'error_spring.png', 'err_spring'),
    ('The long run on the undamped spring, dt 0.1 s: energy and phase error per period', 'drift.png', 'drift'),
]
for title, f, key in plots:
    p(f'- [{title}](png/{f})')
p()
p('Heun coincides with midpoint on these linear scenes (README: same stability polynomial) and is drawn dashed '
  'on top of it. The work-precision cost is `ns_per_sim_s`, the integration alone (no output, no error '
  'measurement) per simulated second; at the largest steps the cannon lands within one or two steps and a '
  'fixed cost per run dominates, so those curves bend back. The data behind the plots:')
p()
keys = ['sweep_cannon', 'sweep_spring', 'sweep_library_cannon', 'sweep_library_spring', 'region', 'map', 'map_library', 'traj_cannon', 'traj_spring', 'traj_cannon_exact',
        'traj_spring_exact', 'err_cannon', 'err_spring', 'drift']
p(block('\n'.join(c for k in keys for c in cmds[k])))
for title, f, key in plots:
    p(f'### {title}')
    p()
    p(f'![{title}](png/{f})')
    p()
if elapsed is not None:
    p(f'_Generated in {elapsed:.1f} s (after the build check)._')
with open(os.path.join(out, 'report.md'), 'w') as f:
    f.write('\n'.join(md) + '\n')
npng = len([f for f in os.listdir(os.path.join(out, 'png')) if f.endswith('.png')])
print(f'scripts/report: wrote {out}/report.md, {npng} PNGs in {out}/png, CSVs in {csvdir}'
      + (f' ({elapsed:.1f} s)' if elapsed is not None else ''))
