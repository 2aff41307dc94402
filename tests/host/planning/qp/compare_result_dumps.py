#!/usr/bin/env python3
"""Compares two qp_dump_results outputs (two builds of the solver, same problems).

Structure must be equal: status, iterations, violated constraint, active-set size, regularised
flag, working set (indices and sides). Numbers (objective, x, multipliers) are compared as
doubles: prints the largest |difference| / max(1, largest |value| of the solve), the largest
max_violation difference, and the largest KKT residuals of each dump. Exit 1 on a structural
difference. Usage: compare_result_dumps.py BEFORE AFTER
"""
import re
import struct
import sys


def to_double(h):
    return struct.unpack('<d', struct.pack('<Q', int(h, 16)))[0]


def fields(line):
    parts = line.split()
    return parts[0], dict(t.split('=', 1) for t in parts[2:])


def numbers(kv):
    out = [to_double(kv['obj'])] + [to_double(h) for h in kv['x'].split(',') if h]
    out += [to_double(e.split(':')[2]) for e in kv.get('W', '').split(',') if e]
    return out


def working_set(kv):
    return [e.split(':')[:2] for e in kv.get('W', '').split(',') if e]


def largest_kkt(lines):
    worst = [0.0, 0.0, 0.0]
    for line in lines:
        m = re.search(r'kkt=(\S+)', line)
        if m:
            worst = [max(a, float(b)) for a, b in zip(worst, m.group(1).split(','))]
    return worst


def main():
    a_lines = open(sys.argv[1]).read().splitlines()
    b_lines = open(sys.argv[2]).read().splitlines()
    if len(a_lines) != len(b_lines):
        print('different numbers of solves')
        return 1
    strip = lambda l: re.sub(r' kkt=\S+', '', l)
    different = structural = 0
    worst, worst_tag, worst_mv = 0.0, '', 0.0
    per_tag = {}
    for la, lb in zip(a_lines, b_lines):
        sa, sb = strip(la), strip(lb)
        tag = sa.split()[0]
        per_tag.setdefault(tag, [0, 0, 0.0])[0] += 1
        if sa == sb:
            continue
        different += 1
        per_tag[tag][1] += 1
        _, a = fields(sa)
        _, b = fields(sb)
        if any(a[k] != b[k] for k in ('st', 'it', 'vc', 'q', 'reg')) or \
                working_set(a) != working_set(b):
            structural += 1
            print('structural difference:', sa[:100])
            continue
        na, nb = numbers(a), numbers(b)
        scale = max(1.0, max(abs(v) for v in na))
        for u, v in zip(na, nb):
            per_tag[tag][2] = max(per_tag[tag][2], abs(u - v) / scale)
            if abs(u - v) / scale > worst:
                worst, worst_tag = abs(u - v) / scale, ' '.join(sa.split()[:2])
        worst_mv = max(worst_mv, abs(to_double(a['mv']) - to_double(b['mv'])))
    print(f'{len(a_lines)} solves, {different} not bit-identical, {structural} with a different '
          f'status/iterations/working set')
    for tag, (count, diff, largest) in per_tag.items():
        print(f'  {tag}: {diff} of {count} not bit-identical, largest difference {largest:.1e}')
    print(f'largest |difference| / max(1, |values|): {worst:.1e} ({worst_tag}); '
          f'largest max_violation difference {worst_mv:.1e}')
    print('largest KKT residuals (stationarity, primal, complementarity): first',
          largest_kkt(a_lines), 'second', largest_kkt(b_lines))
    return 1 if structural else 0


if __name__ == '__main__':
    sys.exit(main())
