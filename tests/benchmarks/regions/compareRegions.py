#!/usr/bin/env python3
"""Puts the region times of a one-thread and a two-thread run side by side (RegionTimes.c):
per OpenMP region function, its calls, seconds inside on one and on two threads, their
ratio, and what the two-thread run lost against half the one-thread time, largest loss
first; names from addr2line. Also the totals: time inside parallel regions on each, and the same by how long a call
takes on one thread (short regions pay the threads' start, end and barriers most).

    compareRegions.py ONE.txt TWO.txt [--rows N]
"""
import argparse
import collections
import re
import subprocess


def read(path):
    """{(object file, offset): (calls, seconds)} from a region-times file."""
    regions = {}
    with open(path) as f:
        for number, line in enumerate(f, 1):
            parts = line.split()
            if len(parts) != 5:
                raise SystemExit('%s:%d: expected 5 fields, found %d' % (path, number, len(parts)))
            _, offset, calls, seconds, obj = parts
            regions[(obj, offset)] = (int(calls), float(seconds))
    return regions


def names(keys):
    """Function names and sources by addr2line, one call per object file."""
    by_object = collections.defaultdict(list)
    for obj, offset in keys:
        by_object[obj].append(offset)
    found = {}
    for obj, offsets in by_object.items():
        out = subprocess.run(['addr2line', '-f', '-C', '-s', '-e', obj] +
                             ['0x' + o for o in offsets],
                             capture_output=True, text=True, check=False).stdout.split('\n')
        for i, offset in enumerate(offsets):
            name = out[2 * i] if 2 * i < len(out) else '?'
            name = re.sub(r'std::vector<double, std::allocator<double> >', 'ScalarList', name)
            name = re.sub(r'Eigen::Matrix<double, 3, 1, 0, 3, 1>', 'Vec3', name)
            name = re.sub(r'Eigen::Matrix<double, 3, 3, 0, 3, 3>', 'Tensor3', name)
            found[(obj, offset)] = name
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('one', help='region times of the one-thread run')
    parser.add_argument('two', help='region times of the two-thread run')
    parser.add_argument('--rows', type=int, default=25)
    args = parser.parse_args()
    one, two = read(args.one), read(args.two)
    keys = sorted(set(one) | set(two))
    label = names(keys)
    rows = []
    for key in keys:
        calls, t1 = one.get(key, (0, 0.0))
        _, t2 = two.get(key, (0, 0.0))
        rows.append((t2 - t1 / 2, t1, t2, calls, label[key]))
    rows.sort(reverse=True)
    total1 = sum(r[1] for r in rows)
    total2 = sum(r[2] for r in rows)
    print('inside parallel regions: %.3f s on 1 thread, %.3f s on 2 threads (%.2fx), '
          '%d region calls' % (total1, total2, total1 / max(total2, 1e-12),
                               sum(r[3] for r in rows)))
    # Regions by the one-thread time of a call.
    bounds = [(0, 50e-6, '< 50 us'), (50e-6, 200e-6, '50-200 us'), (200e-6, 1e-3, '0.2-1 ms'),
              (1e-3, float('inf'), '>= 1 ms')]
    for low, high, name in bounds:
        part = [r for r in rows if low <= r[1] / max(r[3], 1) < high]
        p1, p2 = sum(r[1] for r in part), sum(r[2] for r in part)
        print('  calls of %-9s on 1 thread: %7.3f s on 1 thread, %7.3f s on 2 (%.2fx), '
              '%.3f s lost, %d calls' % (name, p1, p2, p1 / max(p2, 1e-12),
                                         sum(r[0] for r in part), sum(r[3] for r in part)))
    print('%8s %8s %8s %6s %8s %9s  %s' % ('loss[s]', '1thr[s]', '2thr[s]', 'ratio', 'calls',
                                          'us/call', 'region function'))
    for loss, t1, t2, calls, name in rows[:args.rows]:
        print('%8.3f %8.3f %8.3f %6.2f %8d %9.1f  %s'
              % (loss, t1, t2, t1 / max(t2, 1e-12), calls, 1e6 * t1 / max(calls, 1),
                 name[:120]))


if __name__ == '__main__':
    main()
