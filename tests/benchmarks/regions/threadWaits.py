#!/usr/bin/env python3
"""How long each thread of a run waits in the OpenMP runtime, from a perf profile with call
graphs: a sample whose innermost frame lies in libgomp is a thread waiting (at a barrier,
at the end of a region, or docked between regions while the main thread works alone; a
worker waiting at a region's end has no Keelson frame left on its stack either).
Prints per thread its samples and the share spent waiting, and for each thread the
innermost Keelson functions it was waiting in, most samples first.

    OMP_NUM_THREADS=2 perf record -F 300 --call-graph dwarf,8192 -o perf.data \\
        <build>/app/keelson-batch run case.json --threads 2
    perf script -i perf.data -F tid,ip,sym,dso > perf.txt
    threadWaits.py perf.txt [--rows N]

The main thread is the one with the smallest thread id (its id is the process's).
"""
import argparse
import collections
import re


def samples(path):
    """[(tid, [(symbol, dso), ...] innermost first)] from `perf script` output."""
    out, frames, tid = [], [], None
    with open(path, errors='replace') as f:
        for line in f:
            if not line.strip():
                if tid is not None:
                    out.append((tid, frames))
                frames, tid = [], None
            elif not line[0].isspace():
                tid = int(line.split()[0])
            else:
                match = re.match(r'\s*[0-9a-f]+\s+(.*)\s+\((.*)\)\s*$', line)
                if match:
                    frames.append((match.group(1), match.group(2)))
    if tid is not None:
        out.append((tid, frames))
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('perf_script', help='output of perf script -F tid,ip,sym,dso')
    parser.add_argument('--rows', type=int, default=8)
    args = parser.parse_args()
    per_thread = collections.defaultdict(lambda: [0, 0, collections.Counter()])
    for tid, frames in samples(args.perf_script):
        entry = per_thread[tid]
        entry[0] += 1
        if frames and 'libgomp' in frames[0][1]:
            entry[1] += 1
            keelson = [sym for sym, _ in frames if 'keelson' in sym]
            if keelson:
                where = re.sub(r'\(anonymous namespace\)', 'anon', keelson[0])
                where = re.sub(r'\(.*', '', where)[:110]
            else:
                where = 'no Keelson frame (between regions, or at a region\'s end)'
            entry[2][where] += 1
    for number, tid in enumerate(sorted(per_thread)):
        total, waiting, where = per_thread[tid]
        if total < 10:
            continue
        print('thread %d%s: %d samples, %d waiting in libgomp (%.1f %%)'
              % (tid, ' (main)' if number == 0 else '', total, waiting,
                 100.0 * waiting / total))
        for name, count in where.most_common(args.rows):
            print('  %6d  %s' % (count, name))


if __name__ == '__main__':
    main()
