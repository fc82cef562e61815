#!/usr/bin/env python3
"""Helpers of the damBreak comparison between Keelson and interFoam (tests/benchmarks):

  refine-blocks DICT FACTOR     multiply the in-plane cell counts of every block
  deepen-blocks DICT CELLS      make every block CELLS cells deep (a 3D case)
  keelson-case CASE OUT.json    a Keelson case with the settings of the OpenFOAM CASE
  compare CASE RESULTS          front and gauges of both at every common write time
  report ...                    the benchmark table (see --help)

Python 3 standard library only (no pip on the machine)."""

import argparse
import json
import math
import os
import re
import statistics
import sys

# The modules beside this file; no __pycache__ written into the source tree.
sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from cell_boxes import read_cell_boxes  # noqa: E402
from foam_files import read_internal_scalar_field  # noqa: E402
from keelson_case import keelson_case  # noqa: E402
from measures import front_position, gauge_height  # noqa: E402
from runs import interfoam_steps, keelson_steps, read_gnu_time  # noqa: E402
from vtu_reader import VtuFile, read_collection  # noqa: E402

# The measuring lines. Gauges: x = 0.1 m lies inside the initial column (0.1461 m wide),
# where the column's collapse is measured; x = 0.45 m lies downstream of the obstacle
# (0.292 to 0.316 m), where the jet over it lands. Both are mid-cell on the tutorial mesh
# and its refinements. Front: y = 0.005 m, in the first cell row of the tutorial mesh.
GAUGES = [('columnGauge', 0.1), ('downstreamGauge', 0.45)]
FRONT = ('surgeFront', 0.005)
CASE_NAME = 'damBreakInterFoamMesh'


def _rewrite_block_counts(path, counts):
    """Replaces the cell counts (nx ny nz) of every hex block of the blockMeshDict at
    `path` by counts(path, nx, ny, nz); returns how many blocks there were."""
    with open(path) as f:
        text = f.read()

    def rewrite(match):
        nx, ny, nz = counts(path, *(int(n) for n in match.group(2).split()))
        return '%s(%d %d %d)' % (match.group(1), nx, ny, nz)

    rewritten, count = re.subn(r'(hex\s*\([^)]*\)\s*)\((\s*\d+\s+\d+\s+\d+\s*)\)', rewrite,
                               text)
    if count == 0:
        sys.exit('%s: no "hex (...) (nx ny nz)" block found' % path)
    with open(path, 'w') as f:
        f.write(rewritten)
    return count


def refine_blocks(args):
    # The third count is the one cell through the depth of the 2D case: unchanged.
    count = _rewrite_block_counts(
        args.dict, lambda path, nx, ny, nz: (nx * args.factor, ny * args.factor, nz))
    print('%s: %d blocks refined x%d in-plane' % (args.dict, count, args.factor))


def deepen_blocks(args):
    def deepen(path, nx, ny, nz):
        if nz != 1:
            sys.exit('%s: a block is %d cells deep already' % (path, nz))
        return nx, ny, args.cells

    count = _rewrite_block_counts(args.dict, deepen)
    print('%s: %d blocks %d cells deep' % (args.dict, count, args.cells))


def write_keelson_case(args):
    boxes = read_cell_boxes(os.path.join(args.case, 'constant', 'polyMesh'))
    x0 = min(lo[0] for lo in boxes.lower)
    x1 = max(hi[0] for hi in boxes.upper)
    y0 = min(lo[1] for lo in boxes.lower)
    y1 = max(hi[1] for hi in boxes.upper)
    z = 0.5 * (min(lo[2] for lo in boxes.lower) + max(hi[2] for hi in boxes.upper))
    case = keelson_case(args.case, CASE_NAME, [(n, x, y0, y1) for n, x in GAUGES],
                        (FRONT[0], FRONT[1], x0, x1), z)
    with open(args.out, 'w') as f:
        json.dump(case, f, indent=2)
        f.write('\n')
    print('%s: Keelson case on %s (%d cells)' % (args.out, case['mesh']['path'], len(boxes)))


def foam_times(case_dir):
    times = {}
    for name in os.listdir(case_dir):
        try:
            t = float(name)
        except ValueError:
            continue
        if os.path.exists(os.path.join(case_dir, name, 'alpha.water')):
            times[t] = os.path.join(case_dir, name)
    return times


def measure(boxes, alpha):
    values = [front_position(boxes, alpha, FRONT[1])]
    values += [gauge_height(boxes, alpha, x) for _, x in GAUGES]
    return values


def check_same_cells(boxes, vtu):
    """Keelson's cell i must be OpenFOAM's cell i for a cell-by-cell comparison."""
    means = vtu.cell_point_means()
    if len(means) != len(boxes):
        sys.exit('%s has %d cells, the polyMesh %d' % (vtu.path, len(means), len(boxes)))
    worst = max(math.dist(m, boxes.centre(c)) for c, m in enumerate(means))
    if worst > 1e-9:
        sys.exit('%s: cell centres differ from the polyMesh by up to %g m: not the same '
                 'cell order' % (vtu.path, worst))


def compare(args):
    boxes = read_cell_boxes(os.path.join(args.case, 'constant', 'polyMesh'))
    foam = foam_times(args.case)
    keelson = read_collection(os.path.join(args.results, 'fields', args.name + '.pvd'))
    pairs = []
    for t, vtu_path in keelson:
        match = [tf for tf in foam if abs(tf - t) <= 1e-6]
        if match and t <= args.until + 1e-9:
            pairs.append((t, foam[match[0]], vtu_path))
    if not pairs or pairs[0][0] != 0:
        sys.exit('no common write times including t = 0 in %s and %s' % (args.case, args.results))
    check_same_cells(boxes, VtuFile(pairs[0][2]))

    names = ['front y=%g' % FRONT[1]] + ['gauge x=%g' % x for _, x in GAUGES]
    print('%-6s' % 't [s]' + ''.join('| %-30s' % (n + ' [m]: OF, Keelson, cells')
                                     for n in names))
    worst = [(0.0, 0.0)] * len(names)
    rows = []
    for t, foam_dir, vtu_path in pairs:
        alpha_foam = read_internal_scalar_field(os.path.join(foam_dir, 'alpha.water'),
                                                len(boxes))
        alpha_keelson = VtuFile(vtu_path).cell_array('alpha')
        if t == 0:
            # Same box, same cell-centre rule (setFields boxToCell): identical fields.
            start = max(abs(a - b) for a, b in zip(alpha_foam, alpha_keelson))
            if start != 0:
                sys.exit('initial alpha differs by up to %g: the setups do not match' % start)
        row = [t]
        line = '%-6.3f' % t
        for k, ((vf, width), (vk, _)) in enumerate(zip(measure(boxes, alpha_foam),
                                                       measure(boxes, alpha_keelson))):
            # Tolerance in widths of the cell holding interFoam's value, along the line.
            cells = abs(vk - vf) / width
            line += '| %8.4f %8.4f %6.2f%s      ' % (vf, vk, cells,
                                                    '*' if cells > args.tolerance_cells else ' ')
            row += [vf, vk, cells]
            if cells > worst[k][0]:
                worst[k] = (cells, t)
        rows.append(row)
        print(line)
    if args.csv:
        with open(args.csv, 'w') as f:
            f.write('time [s]' + ''.join(',%s.%s' % (n, s) for n in names
                                        for s in ('interFoam [m]', 'Keelson [m]',
                                                  'difference [cells]')) + '\n')
            for row in rows:
                f.write(','.join('%.6g' % v for v in row) + '\n')
    failed = False
    for name, (cells, t) in zip(names, worst):
        verdict = 'ok' if cells <= args.tolerance_cells else 'EXCEEDS'
        failed |= cells > args.tolerance_cells
        print('%-14s largest difference %.2f cell widths at t = %.3f s (tolerance %g): %s'
              % (name, cells, t, args.tolerance_cells, verdict))
    print('%d write times compared, 0 to %g s; * marks a difference above tolerance'
          % (len(pairs), pairs[-1][0]))
    sys.exit(1 if failed else 0)


def report(args):
    boxes = read_cell_boxes(os.path.join(args.case, 'constant', 'polyMesh'))
    n = len(boxes)
    runs = []
    foam = read_gnu_time(args.interfoam_time)
    steps, end = interfoam_steps(args.interfoam_log)
    foam_dir = [d for t, d in foam_times(args.case).items() if abs(t - args.at) <= 1e-6]
    if not foam_dir:
        sys.exit('%s: no write at t = %g s' % (args.case, args.at))
    alpha = read_internal_scalar_field(os.path.join(foam_dir[0], 'alpha.water'), n)
    runs.append(('interFoam', 1, foam, steps, end, measure(boxes, alpha)))
    for spec in args.keelson:
        label, threads, results, time_file = spec.split(',')
        steps, end, _ = keelson_steps(os.path.join(results, 'monitors.csv'))
        entry = [v for t, v in read_collection(os.path.join(results, 'fields',
                                                            CASE_NAME + '.pvd'))
                 if abs(t - args.at) <= 1e-6]
        if not entry:
            sys.exit('%s: no write at t = %g s' % (results, args.at))
        vtu = VtuFile(entry[0])
        check_same_cells(boxes, vtu)
        runs.append((label, int(threads), read_gnu_time(time_file), steps, end,
                     measure(boxes, vtu.cell_array('alpha'))))

    base = runs[0]
    print('damBreak, %d cells, %g s of flow; cell-steps/s = cells x time steps / seconds'
          % (n, args.at))
    head = ('%-10s %3s %5s %8s %7s %7s %9s %9s %6s %6s %7s %6s'
            % ('run', 'thr', 'steps', 't_end[s]', 'wall[s]', 'cpu[s]', 'cs/s wall',
               'cs/s cpu', 'x wall', 'x cpu', 'RSS[MB]', 'x RSS'))
    names = ['front y=%g' % FRONT[1]] + ['gauge x=%g' % x for _, x in GAUGES]
    head += ''.join(' | %-17s' % (name + ' [m]') for name in names)
    print(head)
    print('-' * len(head))
    base_wall = n * base[3] / base[2]['wall']
    base_cpu = n * base[3] / base[2]['cpu']
    for label, threads, t, steps, end, values in runs:
        if t['exit'] != 0:
            print('%s exited with status %d' % (label, t['exit']))
        per_wall = n * steps / t['wall']
        per_cpu = n * steps / t['cpu']
        line = ('%-10s %3d %5d %8.4f %7.1f %7.1f %9.3g %9.3g %6.2f %6.2f %7.1f %6.2f'
                % (label, threads, steps, end, t['wall'], t['cpu'], per_wall, per_cpu,
                   per_wall / base_wall, per_cpu / base_cpu, t['rssMB'],
                   t['rssMB'] / base[2]['rssMB']))
        for (value, _), (reference, width) in zip(values, base[5]):
            line += ' | %7.4f (%+5.2f c)' % (value, (value - reference) / width)
        print(line)
    print('x wall, x cpu, x RSS: ratio to interFoam; (c): difference to interFoam in widths '
          'of the cell holding interFoam\'s value, along the line')
    # Each run on more threads against the one-thread run just before it: on a shared
    # machine the speed of the same run drifts by a third within minutes, so only runs
    # made next to each other are compared, and with repeats their median is the figure.
    speedups, single = [], None
    for r in runs[1:]:
        if r[1] == 1:
            single = r
        elif single:
            speedup = (r[3] / r[2]['wall']) / (single[3] / single[2]['wall'])
            speedups.append(speedup)
            print('%s with %d threads: %.2fx the steps per wall second of %s with 1 thread '
                  'run just before' % (r[0], r[1], speedup, single[0]))
    if len(speedups) > 1:
        print('median of the %d pairs: %.2fx' % (len(speedups), statistics.median(speedups)))
    # One-thread runs pinned to CPUs (labels Keelson@<cpu>): a CPU of a virtual machine can
    # be slower than another for minutes, and an unpinned run lands on either. Each CPU's
    # one-thread times, and every run on more threads against the fastest CPU's median:
    # the figure a one-thread run on the best CPU of the machine sets.
    pinned = {}
    for r in runs[1:]:
        if r[1] == 1 and '@' in r[0]:
            pinned.setdefault(r[0].split('@', 1)[1], []).append(r)
    if pinned:
        def steps_per_second(r):
            return r[3] / r[2]['wall']
        median_rate = {cpu: statistics.median([steps_per_second(r) for r in rs])
                       for cpu, rs in pinned.items()}
        for cpu, rs in sorted(pinned.items()):
            print('1 thread pinned to CPU %s: %d runs, %s s' %
                  (cpu, len(rs), ' / '.join('%.1f' % r[2]['wall'] for r in rs)))
        best_cpu = max(median_rate, key=median_rate.get)
        against_best = [steps_per_second(r) / median_rate[best_cpu]
                        for r in runs[1:] if r[1] > 1]
        if against_best:
            print('runs on more threads against the median one-thread run on the faster CPU '
                  '(CPU %s): %s, median %.2fx' %
                  (best_cpu, ' / '.join('%.2fx' % x for x in against_best),
                   statistics.median(against_best)))


def peer_scaling(args):
    serial = read_gnu_time(args.serial)
    parallel = read_gnu_time(args.parallel)
    for label, t in (('serial', serial), ('2 ranks', parallel)):
        if t['exit'] != 0:
            sys.exit('interFoam (%s) exited with status %d' % (label, t['exit']))
    print('interFoam on 2 MPI ranks: wall %.1f s against %.1f s serial, %.2fx its own '
          'serial speed (same case and steps)'
          % (parallel['wall'], serial['wall'], serial['wall'] / parallel['wall']))


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = parser.add_subparsers(dest='command', required=True)
    p = sub.add_parser('refine-blocks')
    p.add_argument('dict')
    p.add_argument('factor', type=int)
    p.set_defaults(run=refine_blocks)
    p = sub.add_parser('deepen-blocks')
    p.add_argument('dict')
    p.add_argument('cells', type=int)
    p.set_defaults(run=deepen_blocks)
    p = sub.add_parser('keelson-case')
    p.add_argument('case')
    p.add_argument('out')
    p.set_defaults(run=write_keelson_case)
    p = sub.add_parser('compare')
    p.add_argument('case')
    p.add_argument('results')
    p.add_argument('--until', type=float, required=True)
    p.add_argument('--tolerance-cells', type=float, required=True)
    p.add_argument('--csv')
    p.add_argument('--name', default=CASE_NAME,
                   help="the Keelson case's name (its results' fields/NAME.pvd)")
    p.set_defaults(run=compare)
    p = sub.add_parser('report')
    p.add_argument('--case', required=True)
    p.add_argument('--at', type=float, required=True, help='time of the front [s]')
    p.add_argument('--interfoam-time', required=True, help='/usr/bin/time -v output')
    p.add_argument('--interfoam-log', required=True)
    p.add_argument('--keelson', action='append', default=[],
                   help='label,threads,results folder,/usr/bin/time -v output')
    p.set_defaults(run=report)
    p = sub.add_parser('peer-scaling')
    p.add_argument('--serial', required=True, help='/usr/bin/time -v output, serial run')
    p.add_argument('--parallel', required=True, help='/usr/bin/time -v output, 2 ranks')
    p.set_defaults(run=peer_scaling)
    args = parser.parse_args()
    args.run(args)


if __name__ == '__main__':
    main()
