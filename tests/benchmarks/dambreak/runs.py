"""What one run cost: /usr/bin/time -v output, interFoam's log and Keelson's monitors."""

import csv
import re


def _time_entry(text, label, path):
    match = re.search(r'^\s*' + re.escape(label) + r':\s*(\S+)\s*$', text, re.M)
    if match is None:
        raise ValueError('%s: no "%s" (is it /usr/bin/time -v output?)' % (path, label))
    return match.group(1)


def read_gnu_time(path):
    """Wall, CPU (user + system) seconds and peak resident memory [MB] from time -v."""
    with open(path) as f:
        text = f.read()
    clock = _time_entry(text, 'Elapsed (wall clock) time (h:mm:ss or m:ss)', path)
    wall = 0.0
    for part in clock.split(':'):
        wall = 60 * wall + float(part)
    cpu = float(_time_entry(text, 'User time (seconds)', path)) + \
        float(_time_entry(text, 'System time (seconds)', path))
    rss = float(_time_entry(text, 'Maximum resident set size (kbytes)', path)) / 1024
    status = int(_time_entry(text, 'Exit status', path))
    return {'wall': wall, 'cpu': cpu, 'rssMB': rss, 'exit': status}


def interfoam_steps(log_path):
    """Time steps of an interFoam log and the end time reached."""
    with open(log_path) as f:
        times = re.findall(r'^Time = (\S+)\s*$', f.read(), re.M)
    if not times:
        raise ValueError('%s: no "Time =" line; did interFoam run?' % log_path)
    return len(times), float(times[-1])


def keelson_steps(monitors_path):
    """Time steps in a Keelson monitors.csv (one row a step), the end time reached and the
    last row as a dict."""
    with open(monitors_path) as f:
        rows = [r for r in csv.reader(line for line in f if not line.startswith('#'))]
    header, data = rows[0], rows[1:]
    if not data:
        raise ValueError('%s: no time step recorded' % monitors_path)
    last = dict(zip(header, data[-1]))
    return len(data), float(last['time [s]']), last
