"""Issue 48: how far a `--stable` set (`generate(stable=True)`) changes under a local edit.

A density picture painted dark in a disc of 5% of the box, and a triangle's apex moved
by (0.02, -0.02): prints each pair of sets' sizes and the share of the samples farther
than 4 r_max from the edit (inside both triangles) that keep their bits, and the close
pairs `stats` finds. Usage: `.venv/bin/python scripts/stable_edit.py` (the package built
with `maturin develop`)."""
import numpy as np, poisson_lab as pl, time
n = 512
yy, xx = np.mgrid[0:n, 0:n]
u, v = (xx + 0.5) / n, (yy + 0.5) / n
base = 0.4 + 0.4 * u                        # a ramp
disc = np.sqrt(0.05 / np.pi)
inside = np.hypot(u - 0.5, v - 0.5) < disc
edited = base.copy(); edited[inside] = 0.05   # painted dark (dense) in a disc of 5%
rmin, rmax = 0.0015, 0.003
def run(pic):
    t = time.perf_counter()
    p = pl.generate(2, stable=True, density=pic, rmin=rmin, rmax=rmax, seed=1)
    return p, time.perf_counter() - t
a, ta = run(base); b, tb = run(edited)
# the picture's row 0 is the top: y = 1 - v; the disc is centred, so symmetric
far = lambda p: {(x.tobytes(), y.tobytes()) for x, y in p[np.hypot(p[:, 0] - 0.5, p[:, 1] - 0.5) > disc + 4 * rmax]}
fa, fb = far(a), far(b)
print(len(a), len(b), "far kept", len(fa & fb) / len(fa), "of", len(fa))
for p in (a, b):
    st = pl.stats(p, density=edited if p is b else base, rmin=rmin, rmax=rmax)
    print("pairs closer:", st["pairs_closer_than_radius"])
# a polygon's vertex moved
tri1 = {"type": "Polygon", "coordinates": [[[0.1, 0.1], [0.9, 0.1], [0.5, 0.9], [0.1, 0.1]]]}
tri2 = {"type": "Polygon", "coordinates": [[[0.1, 0.1], [0.9, 0.1], [0.52, 0.88], [0.1, 0.1]]]}
r = 0.002
pa = pl.generate(2, r, stable=True, polygon=tri1, seed=2)
pb = pl.generate(2, r, stable=True, polygon=tri2, seed=2)
# far from the moved vertex's two edges: farther than 4 r from the region between them,
# which lies within 0.03 of the segments from (0.1,0.1)/(0.9,0.1) to the apex
def seg_dist(p, a, b):
    a, b = np.array(a), np.array(b); t = np.clip(((p - a) @ (b - a)) / ((b - a) @ (b - a)), 0, 1)
    return np.hypot(*(p - (a + t[:, None] * (b - a))).T)
def far2(p):
    d = np.minimum.reduce([seg_dist(p, s, e) for s, e in [((0.1, 0.1), (0.5, 0.9)), ((0.9, 0.1), (0.5, 0.9)), ((0.1, 0.1), (0.52, 0.88)), ((0.9, 0.1), (0.52, 0.88))]])
    def inside(p, tri):
        (x1, y1), (x2, y2), (x3, y3) = tri["coordinates"][0][:3]
        def side(ax, ay, bx, by):
            return (bx - ax) * (p[:, 1] - ay) - (by - ay) * (p[:, 0] - ax)
        s1, s2, s3 = side(x1, y1, x2, y2), side(x2, y2, x3, y3), side(x3, y3, x1, y1)
        return ((s1 > 0) & (s2 > 0) & (s3 > 0)) | ((s1 < 0) & (s2 < 0) & (s3 < 0))
    q = p[(d > 4 * r) & inside(p, tri1) & inside(p, tri2)]
    return {(x.tobytes(), y.tobytes()) for x, y in q}
ga, gb = far2(pa), far2(pb)
print("polygon:", len(pa), len(pb), "far kept", len(ga & gb) / len(ga), "of", len(ga))
