#!/usr/bin/env python3
"""Independent exact check of a layout result.json (satlayout layout optimize /
layout design), written apart from the C++ verifier: exact rectangle and
circle geometry (separating axes, point-rectangle distance), containment in
each face's rectangular outline, keep-out circles, the CoM box from the mass-
weighted positions of every part, and the near / far / near-wall rules.
Prints one line per failure and a verdict; exit 0 when everything holds."""
import json
import math
import sys

TOL = None  # geometric tolerance, from the file's optimizer.tolerance


def corners(c):
    x, y, _ = c["position"]
    if c["shape"] == "cylinder":
        return None
    a, b = c["size"][0] / 2, c["size"][1] / 2
    t = math.radians(c["rotation_deg"])
    ct, st = math.cos(t), math.sin(t)
    return [(x + ct * u * a - st * v * b, y + st * u * a + ct * v * b) for u, v in ((-1, -1), (1, -1), (1, 1), (-1, 1))]


def axes(poly):
    out = []
    for i in range(4):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % 4]
        n = math.hypot(x2 - x1, y2 - y1)
        out.append(((y1 - y2) / n, (x2 - x1) / n))
    return out


def rect_rect_separation(p, q):
    """Largest separating gap over the edge normals (negative: penetration depth)."""
    best = -math.inf
    for ax in axes(p) + axes(q):
        pp = [ax[0] * x + ax[1] * y for x, y in p]
        qq = [ax[0] * x + ax[1] * y for x, y in q]
        best = max(best, max(min(qq) - max(pp), min(pp) - max(qq)))
    return best


def point_rect_distance(pt, poly):
    """Signed distance from a point to a convex polygon (negative inside)."""
    inside = all((poly[(i + 1) % 4][0] - poly[i][0]) * (pt[1] - poly[i][1]) -
                 (poly[(i + 1) % 4][1] - poly[i][1]) * (pt[0] - poly[i][0]) >= 0 for i in range(4))
    d = math.inf
    for i in range(4):
        (x1, y1), (x2, y2) = poly[i], poly[(i + 1) % 4]
        dx, dy = x2 - x1, y2 - y1
        s = max(0.0, min(1.0, ((pt[0] - x1) * dx + (pt[1] - y1) * dy) / (dx * dx + dy * dy)))
        d = min(d, math.hypot(pt[0] - x1 - s * dx, pt[1] - y1 - s * dy))
    return -d if inside else d


def separation(a, b):
    pa, pb = corners(a), corners(b)
    ca, cb = a["position"][:2], b["position"][:2]
    if pa is None and pb is None:
        return math.dist(ca, cb) - a["radius"] - b["radius"]
    if pa is None:
        return point_rect_distance(ca, pb) - a["radius"]
    if pb is None:
        return point_rect_distance(cb, pa) - b["radius"]
    return rect_rect_separation(pa, pb)


def main(path):
    r = json.load(open(path))
    tol = r["optimizer"]["tolerance"]
    failures = []
    comps = r["components"]
    by_name = {c["name"]: c for c in comps}
    faces = {d["face"]: d for d in r["domains"]}
    checks = 0
    for i, a in enumerate(comps):
        d = faces[a["face"]]
        o = d["outline"]
        assert o["shape"] == "rectangle" and o.get("rotation_deg", 0) == 0 and o["center"] == [0, 0]
        hx, hy = o["size"][0] / 2, o["size"][1] / 2
        pts = corners(a)
        x, y = a["position"][:2]
        if pts is None:
            excess = max(abs(x) + a["radius"] - hx, abs(y) + a["radius"] - hy)
        else:
            excess = max(max(abs(px) - hx, abs(py) - hy) for px, py in pts)
        checks += 1
        if excess > tol:
            failures.append(f"{a['name']} leaves {a['face']} by {excess:.3g} m")
        for k in d.get("keep_outs", []):
            assert k["shape"] == "circle"
            gap = (math.dist((x, y), k["center"]) if pts is None else point_rect_distance(k["center"], pts))
            gap -= k["radius"] + (a["radius"] if pts is None else 0)
            checks += 1
            if gap < -tol:
                failures.append(f"{a['name']} enters the keep-out of {a['face']} by {-gap:.3g} m")
        for b in comps[i + 1:]:
            if b["face"] != a["face"]:
                continue
            s = separation(a, b)
            checks += 1
            if s < -tol:
                failures.append(f"{a['name']} and {b['name']} overlap by {-s:.3g} m")
    # CoM from every part's mass and position.
    parts = comps + r.get("fixed_parts", [])
    m = sum(p["mass"] for p in parts)
    com = [sum(p["mass"] * p["position"][k] for p in parts) / m for k in range(3)]
    req = r["requirements"]
    if "com" in req:
        for k in range(2):
            checks += 1
            err = abs(com[k] - req["com"]["expected"][k])
            if err > req["com"]["tolerance"][k]:
                failures.append(f"CoM {'xy'[k]} error {err:.4g} m > {req['com']['tolerance'][k]}")

    def centre_distance(rule):
        return math.dist(by_name[rule["a"]]["position"][:2], by_name[rule["b"]]["position"][:2])

    for rule in req.get("near", []):
        checks += 1
        if centre_distance(rule) > rule["distance"]:
            failures.append(f"near {rule['a']}-{rule['b']}: {centre_distance(rule):.4f} > {rule['distance']}")
    for rule in req.get("far", []):
        checks += 1
        if centre_distance(rule) < rule["distance"]:
            failures.append(f"far {rule['a']}-{rule['b']}: {centre_distance(rule):.4f} < {rule['distance']}")
    for rule in req.get("near_wall", []):
        c = by_name[rule["part"]]
        o = faces[c["face"]]["outline"]["size"]
        axis = 0 if rule["wall"] in ("+x", "-x") else 1
        sign = 1 if rule["wall"][0] == "+" else -1
        dist = o[axis] / 2 - sign * c["position"][axis]
        checks += 1
        if dist > rule["distance"]:
            failures.append(f"near wall {rule['part']} {rule['wall']}: {dist:.4f} > {rule['distance']}")
    for f in failures:
        print(f)
    print(f"{path}: {'exactly feasible' if not failures else 'VIOLATED'} ({checks} checks, {len(failures)} failed), "
          f"CoM ({1e3 * com[0]:.4f}, {1e3 * com[1]:.4f}, {1e3 * com[2]:.3f}) mm")
    return 0 if not failures else 3


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
