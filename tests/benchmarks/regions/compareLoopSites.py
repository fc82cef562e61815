#!/usr/bin/env python3
"""Puts the loop site times of a one-thread and a two-thread run side by side: per loop
site (one loop body of the solver, solver/core/ThreadBalance.h), the threads' busy seconds
on one thread and on two, their ratio (above 1: the two threads together worked longer
than one did alone: data that moves between their caches, memory bandwidth), the idle
seconds at the site's loop ends on two threads and thread 0's share; the sites that cost
the two-thread run most first (extra busy time plus idle time).

    KEELSON_LOOP_SITE_TIMES=one.csv keelson-batch run CASE --threads 1
    KEELSON_LOOP_SITE_TIMES=two.csv keelson-batch run CASE --threads 2
    compareLoopSites.py one.csv two.csv [--rows N]
"""
import argparse
import csv
import re


def short(name):
    """The loop body's type out of the compiler's name of loopSite<Body>(), without
    argument lists."""
    match = re.search(r'Body = (.*?)(?:; |\]$)', name)
    body = match.group(1) if match else name
    for _ in range(4):
        body = re.sub(r'\([^()]*\)', '()', body)
    return body


def read(path):
    """{site: (busy, idle, share)} from a loop site times file; sites of one name added."""
    sites = {}
    with open(path, newline='') as f:
        rows = csv.reader(f)
        header = next(rows, None)
        if header is None or len(header) != 4:
            raise SystemExit('%s: expected the header of KEELSON_LOOP_SITE_TIMES' % path)
        for number, row in enumerate(rows, 2):
            if len(row) != 4:
                raise SystemExit('%s:%d: expected 4 fields, found %d' % (path, number, len(row)))
            busy, idle, share = (float(v) for v in row[:3])
            name = short(row[3])
            old = sites.get(name, (0.0, 0.0, share))
            sites[name] = (old[0] + busy, old[1] + idle, share)
    return sites


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('one')
    parser.add_argument('two')
    parser.add_argument('--rows', type=int, default=25)
    args = parser.parse_args()
    one, two = read(args.one), read(args.two)
    total_one = sum(v[0] for v in one.values())
    total_two = sum(v[0] for v in two.values())
    idle_two = sum(v[1] for v in two.values())
    print('busy at the loop sites: %.2f s on one thread, %.2f s on two (%.3fx); '
          'idle at their ends on two: %.2f s' % (total_one, total_two,
                                                 total_two / max(total_one, 1e-12), idle_two))
    print('%8s %8s %7s %8s %7s  %s' % ('busy 1', 'busy 2', 'ratio', 'idle 2', 'share0', 'site'))
    def cost(name):
        b1 = one.get(name, (0.0, 0.0, 0.0))[0]
        b2, i2, _ = two.get(name, (0.0, 0.0, 0.0))
        return b2 - b1 + i2
    for name in sorted(set(one) | set(two), key=cost, reverse=True)[:args.rows]:
        b1 = one.get(name, (0.0, 0.0, 0.0))[0]
        b2, i2, s2 = two.get(name, (0.0, 0.0, 0.0))
        ratio = '%7.2f' % (b2 / b1) if b1 > 0 else '      -'
        print('%8.3f %8.3f %s %8.3f %7.3f  %s' % (b1, b2, ratio, i2, s2, name[:140]))


if __name__ == '__main__':
    main()
