#!/usr/bin/env python3
"""Exchanges a finished layout leaves on the table, and what the CoM box says to them.

usage: deck_exchanges.py RESULT_DIR PROBLEM.yaml [EXCESS_MM ...]

For the layout in RESULT_DIR/result.json (from `satlayout layout optimize
PROBLEM.yaml`) it takes every pair of movable parts whose footprint areas
lie within 50 % of the larger (the swap descent's `swap_similar_area`),
exchanges their x, y (each part keeps its angle, so its own inertia is
unchanged) and computes the objective f = |Ixy| + |Iyz| + |Izx| about the
new CoM exactly, as point masses plus the layout's own-inertia remainder;
then the same for every two disjoint exchanges at once. It counts those
that lower f and, of them, those whose CoM stays within the problem's CoM
box widened by EXCESS_MM (default 0 and 1 mm), with the best relative gain.
No local solve: an exchange may still overlap its neighbours (docs/
benchmarks.md, "the decks' gap by budget").
"""
import itertools
import json
import re
import sys


def mass_products(points):
    """CoM and (Ixy, Iyz, Ixz) about it (positive-sum) of (mass, [x, y, z]) points."""
    m = sum(p[0] for p in points)
    c = [sum(p[0] * p[1][k] for p in points) / m for k in range(3)]
    def prod(a, b):
        return sum(p[0] * (p[1][a] - c[a]) * (p[1][b] - c[b]) for p in points)
    return c, (prod(0, 1), prod(1, 2), prod(0, 2))


def area(c):
    return c['size'][0] * c['size'][1] if c['shape'] == 'box' else 3.141592653589793 * c['radius'] ** 2


def main():
    result_dir, problem = sys.argv[1], sys.argv[2]
    excesses = [float(x) / 1000 for x in sys.argv[3:]] or [0.0, 0.001]
    r = json.load(open(result_dir + '/result.json'))
    m = re.search(r'com: \{expected: \[([^,]+), ([^\]]+)\], tolerance: \[([^,]+), ([^\]]+)\]', open(problem).read())
    expected = (float(m.group(1)), float(m.group(2)))
    tolerance = (float(m.group(3)), float(m.group(4)))
    movable = [c for c in r['components'] if not c['fixed']]
    still = [(c['mass'], c['position']) for c in r['components'] if c['fixed']]
    still += [(p['mass'], p['position']) for p in r.get('fixed_parts', [])]
    reported = r['mass_properties']['products']
    f_now = abs(reported['Ixy']) + abs(reported['Iyz']) + abs(reported['Ixz'])
    com_points, points_now = mass_products([(c['mass'], c['position']) for c in movable] + still)
    com_now = r['mass_properties']['com']
    if max(abs(com_points[k] - com_now[k]) for k in range(3)) > 1e-9:
        sys.exit(f'{result_dir}/result.json: the parts do not give its CoM {com_now} (got {com_points})')
    own = (reported['Ixy'] - points_now[0], reported['Iyz'] - points_now[1], reported['Ixz'] - points_now[2])

    def after(exchanges):
        pos = [list(c['position']) for c in movable]
        for i, j in exchanges:
            pos[i][:2], pos[j][:2] = pos[j][:2], pos[i][:2]
        com, p = mass_products([(c['mass'], pos[k]) for k, c in enumerate(movable)] + still)
        return com, sum(abs(p[k] + own[k]) for k in range(3))

    n = len(movable)
    pairs = [(i, j) for i in range(n) for j in range(i + 1, n)
             if abs(area(movable[i]) - area(movable[j])) <= 0.5 * max(area(movable[i]), area(movable[j]))]
    singles = [after([p]) for p in pairs]
    doubles = [after([pairs[a], pairs[b]]) for a, b in itertools.combinations(range(len(pairs)), 2)
               if len(set(pairs[a]) | set(pairs[b])) == 4]
    lower = lambda moves: [mv for mv in moves if mv[1] < f_now * (1 - 1e-6)]
    for excess in excesses:
        inside = lambda com: all(abs(com[k] - expected[k]) <= tolerance[k] + excess + 1e-12 for k in range(2))
        line = f'{problem}: f {f_now:.4f} kg*m^2, CoM box + {1000 * excess:.1f} mm:'
        for name, moves in (('single', singles), ('double', doubles)):
            better = lower(moves)
            kept = [f for com, f in better if inside(com)]
            best = f'{100 * (min(kept) / f_now - 1):+.1f} %' if kept else '-'
            lowest = f'{100 * (min(f for _, f in better) / f_now - 1):+.1f} %' if better else '-'
            line += f' {name} {len(moves)}, lower {len(better)} (best {lowest}), in the box {len(kept)} (best {best});'
        print(line)


if __name__ == '__main__':
    main()
