#!/usr/bin/python3
"""The mesh-denoising evaluation of doc/mesh_denoising.md: noisy versions of clean meshes, three
kinds of noise at six levels, fixed seeds, this module's filter beside two peers, scored with the
evaluation's meshmetrics.py (Ea: mean face-normal angle to the clean mesh, degrees; Ev: mean
vertex distance over the bounding-box diagonal).

  /usr/bin/python3 scripts/eval_mesh.py [--half held-out|tune|all] [--pairs] [--scan] [--build build]

Needs the standalone build's build/bin/trilateral_mesh_peers (built when OpenMesh is found) and
the evaluation data and tools in ../shared (--shared). Prints markdown tables.

The clean meshes are split into two fixed halves. Every constant of the module's defaults was
chosen on the "tune" half; the "held-out" half was scored only to report it. Meshes of one shape
(the three bunnies, the two fandisks) are in the same half.
"""
import argparse
import hashlib
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor

import numpy as np

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

# (name, path under data/mesh, half)
MESHES = [
    ("libigl_fandisk", "clean/libigl_fandisk.off", "tune"),
    ("gd_Fandisk", "pairs/gd_Fandisk0.3/Original.obj", "tune"),
    ("gd_Block", "pairs/gd_Block0.4/Original.obj", "tune"),
    ("libigl_knight", "clean/libigl_decimated-knight.off", "tune"),
    ("libigl_bunny", "clean/libigl_bunny.off", "held-out"),
    ("npm_bunny", "clean/npm_bunny_1.0.1.off", "held-out"),
    ("gd_Bunny", "pairs/gd_Bunny0.2/Original.obj", "held-out"),
    ("gd_SharpSphere", "pairs/gd_SharpSphere0.3/Original.obj", "held-out"),
    ("gd_Twelve", "pairs/gd_Twelve0.5Impulsive/Original.obj", "held-out"),
]
LEVELS = [0.05, 0.1, 0.2, 0.3, 0.5, 0.7]
KINDS = ["normal", "random", "impulsive"]
KIND_TEXT = {
    "normal": "Gaussian along the vertex normal",
    "random": "Gaussian in a random direction",
    "impulsive": "impulsive (5 % of the vertices, Gaussian along the normal)",
}
IMPULSIVE_FRACTION = 0.05
PAIRS = ["gd_Block0.4", "gd_Bunny0.2", "gd_Fandisk0.3", "gd_Fandisk0.7", "gd_SharpSphere0.3",
         "gd_Twelve0.5Impulsive"]
METHODS = ["trilateral", "bilateral-normal", "openmesh-laplace"]
METHOD_TEXT = {
    "input": "input",
    "trilateral": "this module",
    "trilateral-closed": "closed form",
    "bilateral-normal": "bilateral normal",
    "openmesh-laplace": "OpenMesh Laplace",
}
# Methods whose results change with the module (re-run when the library changes).
MODULE_METHODS = {"trilateral", "trilateral-closed"}


def load_metrics(shared):
    sys.path.insert(0, os.path.join(shared, "tools"))
    import meshmetrics  # noqa: E402
    return meshmetrics


def mean_edge(mm, V, F):
    E = mm.edges_unique(F)
    return float(np.mean(np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)))


def vertex_normals(V, F):
    """Area-weighted vertex normals (zero for vertices of no face)."""
    n = np.cross(V[F[:, 1]] - V[F[:, 0]], V[F[:, 2]] - V[F[:, 0]])   # twice the area times the normal
    N = np.zeros_like(V)
    for k in range(3):
        np.add.at(N, F[:, k], n)
    length = np.linalg.norm(N, axis=1)
    N[length > 0] /= length[length > 0, None]
    return N


def add_noise(V, F, edge, kind, level, seed):
    rng = np.random.default_rng(seed)
    sigma = level * edge
    N = vertex_normals(V, F)
    out = V.copy()
    if kind == "normal":
        out += N * rng.normal(0.0, sigma, len(V))[:, None]
    elif kind == "random":
        d = rng.normal(size=(len(V), 3))
        d /= np.linalg.norm(d, axis=1)[:, None]
        out += d * rng.normal(0.0, sigma, len(V))[:, None]
    elif kind == "impulsive":
        idx = rng.choice(len(V), size=max(1, int(round(IMPULSIVE_FRACTION * len(V)))), replace=False)
        out[idx] += N[idx] * rng.normal(0.0, sigma, len(idx))[:, None]
    else:
        raise ValueError(kind)
    return out


def file_hash(paths):
    h = hashlib.sha1()
    for p in paths:
        if os.path.exists(p):
            with open(p, "rb") as fh:
                h.update(fh.read())
    return h.hexdigest()[:16]


class Runner:
    def __init__(self, args, mm):
        self.args = args
        self.mm = mm
        self.bin = os.path.join(args.build, "bin", "trilateral_mesh_peers")
        if not os.path.exists(self.bin):
            sys.exit("%s not found: build the standalone build with OpenMesh (libopenmesh-dev)" % self.bin)
        libs = [os.path.join(args.build, "lib", f) for f in sorted(os.listdir(os.path.join(args.build, "lib")))
                if f.startswith("libopencv_trilateral")]
        self.module_hash = file_hash([self.bin] + libs)
        self.cache_path = os.path.join(args.work, "results.json")
        self.cache = {}
        if os.path.exists(self.cache_path):
            with open(self.cache_path) as fh:
                self.cache = json.load(fh)

    def save(self):
        with open(self.cache_path + ".tmp", "w") as fh:
            json.dump(self.cache, fh, indent=0, sort_keys=True)
        os.replace(self.cache_path + ".tmp", self.cache_path)

    def key(self, method, name):
        return "%s|%s|%s" % (method, name, self.module_hash if method in MODULE_METHODS else "peer")

    def score(self, Vr, Fr, Vg, Fg):
        r = self.mm.compute_metrics(Vr, Fr, Vg, Fg, surface=False)
        return {"ea": r["normal_angle_mean_deg"], "ev": r["vertex_dist_mean_bbox"],
                "ev_edge": r["vertex_dist_mean_edge"]}

    def run(self, method, name, noisy_path, truth, need_output=False):
        """Runs a method on a noisy file and scores it against truth = (V, F); cached (run again
        when need_output and the output file is gone)."""
        k = self.key(method, name)
        out_dir = os.path.join(self.args.work, "out", method)
        out = os.path.join(out_dir, name + ".off")
        if k in self.cache and (not need_output or os.path.exists(out)):
            return self.cache[k]
        os.makedirs(out_dir, exist_ok=True)
        cmd = [self.bin, method, noisy_path, out, "--threads=%d" % self.args.threads]
        p = subprocess.run(cmd, capture_output=True, text=True)
        if p.returncode != 0:
            raise RuntimeError("%s failed:\n%s%s" % (" ".join(cmd), p.stdout, p.stderr))
        ms = float([l for l in p.stdout.splitlines() if l.startswith("ms=")][-1][3:])
        V, F = self.mm.read_mesh(out)
        s = self.score(V, F, truth[0], truth[1])
        s["ms"] = ms
        self.cache[k] = s
        return s


def evaluate(args, mm, runner):
    """Rows: dicts with mesh, half, kind, level and the scores of input and each method."""
    noisy_dir = os.path.join(args.work, "noisy")
    os.makedirs(noisy_dir, exist_ok=True)
    jobs = []
    rows = []
    for mi, (mesh, rel, half) in enumerate(MESHES):
        if args.half != "all" and half != args.half and not args.everything:
            continue
        V, F = mm.read_mesh(os.path.join(args.shared, "data", "mesh", rel))
        F = mm.triangulate(F)
        edge = mean_edge(mm, V, F)
        cases = [("clean", 0.0)] + [(k, l) for k in KINDS for l in args.levels]
        for kind, level in cases:
            name = "%s_%s_%g" % (mesh, kind, level)
            path = os.path.join(noisy_dir, name + ".off")
            if kind == "clean":
                Vn = V
            else:
                seed = 1000 * mi + 100 * KINDS.index(kind) + LEVELS.index(level)
                # As the programs read it (OpenMesh's float coordinates), so that an output equal to
                # its input scores as its input.
                Vn = add_noise(V, F, edge, kind, level, seed).astype(np.float32).astype(np.float64)
            if not os.path.exists(path):
                mm.write_off(path, Vn, F)
            row = {"mesh": mesh, "half": half, "kind": kind, "level": level,
                   "input": runner.score(Vn, F, V, F)}
            rows.append(row)
            for m in args.methods:
                jobs.append((row, m, name, path, (V, F)))
    with ThreadPoolExecutor(max_workers=args.jobs) as ex:
        futures = [(row, m, ex.submit(runner.run, m, name, path, truth)) for row, m, name, path, truth in jobs]
        for i, (row, m, fut) in enumerate(futures):
            row[m] = fut.result()
            if i % 50 == 49:
                runner.save()
    runner.save()
    return rows


def fmt_ev(v):
    return "%.3f" % (v * 1e3)


def noise_tables(rows, methods, half):
    sel = [r for r in rows if (half == "all" or r["half"] == half) and r["kind"] != "clean"]
    if not sel:
        return ""
    names = sorted({r["mesh"] for r in sel}, key=[m[0] for m in MESHES].index)
    cols = ["input"] + methods
    out = ["**%s** (%s): mean over the meshes of Ea (degrees) / Ev (x 1e-3 of the bounding-box "
           "diagonal). Bar: at 0.05 Ea no worse than the input's; from 0.1 on, Ea below both peers' and Ev "
           "no worse than the bilateral normal filter's." % (half, ", ".join(names)), ""]
    out.append("| noise | level | " + " | ".join(METHOD_TEXT[c] for c in cols) + " | bar |")
    out.append("|---|---:|" + "---:|" * len(cols) + "---|")
    met_all = True
    for kind in KINDS:
        for level in LEVELS:
            rs = [r for r in sel if r["kind"] == kind and r["level"] == level]
            ea = {c: np.mean([r[c]["ea"] for r in rs]) for c in cols}
            ev = {c: np.mean([r[c]["ev"] for r in rs]) for c in cols}
            cells = ["%.2f / %s" % (ea[c], fmt_ev(ev[c])) for c in cols]
            bar = ""
            if "trilateral" in cols:
                t = "trilateral"
                if level < 0.1:
                    ok = ea[t] <= ea["input"]
                else:
                    peers = [c for c in ("bilateral-normal", "openmesh-laplace") if c in cols]
                    ok = all(ea[t] < ea[p] for p in peers) and \
                        ("bilateral-normal" not in cols or ev[t] <= ev["bilateral-normal"])
                bar = "met" if ok else "**not met**"
                met_all &= ok
            out.append("| %s | %g | %s | %s |" % (kind, level, " | ".join(cells), bar))
    out.append("")
    if "trilateral" in cols:
        out.append("Bar met in every row: %s." % ("yes" if met_all else "**no**"))
        out.append("")
    return "\n".join(out)


def summary(rows, half):
    """One line: mean Ea of the module, of its best rival per row, the rows not met, and the clean meshes."""
    sel = [r for r in rows if (half == "all" or r["half"] == half)]
    noisy = [r for r in sel if r["kind"] != "clean"]
    cells = sorted({(r["kind"], r["level"]) for r in noisy})
    ours, best, failed = [], [], []
    for kind, level in cells:
        rs = [r for r in noisy if r["kind"] == kind and r["level"] == level]
        t = np.mean([r["trilateral"]["ea"] for r in rs])
        rivals = [np.mean([r["input"]["ea"] for r in rs])] if level < 0.1 else \
            [np.mean([r[p]["ea"] for r in rs]) for p in ("bilateral-normal", "openmesh-laplace") if p in rs[0]]
        ours.append(t)
        best.append(min(rivals))
        if t >= min(rivals) + (1e-9 if level >= 0.1 else 0):
            failed.append("%s %g (%.2f vs %.2f)" % (kind, level, t, min(rivals)))
    worse = sum(1 for r in noisy if r["trilateral"]["ea"] > r["input"]["ea"])
    clean = " ".join("%s %.2f/%.3f" % (r["mesh"], r["trilateral"]["ea"], r["trilateral"]["ev_edge"])
                     for r in sel if r["kind"] == "clean")
    return "%s: mean Ea %.3f (best rival %.3f); worse than input %d/%d; not met: %s | clean %s" % (
        half, np.mean(ours), np.mean(best), worse, len(noisy), ", ".join(failed) or "none", clean)


def never_worse_table(rows, methods):
    """Cases where a method's Ea is above its input's; the clean meshes."""
    out = []
    for m in methods:
        worse = [r for r in rows if r["kind"] != "clean" and r[m]["ea"] > r["input"]["ea"]]
        total = len([r for r in rows if r["kind"] != "clean"])
        # Every case of the module (what the never-worse bar is about); the first 12 of a peer's.
        shown = worse if m in MODULE_METHODS else worse[:12]
        lst = ", ".join("%s %s %g (%.2f > %.2f)" % (r["mesh"], r["kind"], r["level"], r[m]["ea"], r["input"]["ea"])
                        for r in shown)
        out.append("- %s: output Ea above the input's in %d of %d noisy cases%s" %
                   (METHOD_TEXT[m], len(worse), total, (": " + lst + (" ..." if len(worse) > len(shown) else "")) if worse else ""))
    out.append("")
    clean = [r for r in rows if r["kind"] == "clean"]
    if clean:
        out.append("Clean meshes through each method: Ea to the clean mesh (degrees) / mean vertex move "
                   "(mean edge lengths).")
        out.append("")
        out.append("| mesh | half | " + " | ".join(METHOD_TEXT[m] for m in methods) + " |")
        out.append("|---|---|" + "---:|" * len(methods))
        for r in clean:
            out.append("| %s | %s | %s |" % (r["mesh"], r["half"],
                                             " | ".join("%.3f / %.4f" % (r[m]["ea"], r[m]["ev_edge"]) for m in methods)))
        out.append("")
    return "\n".join(out)


def pairs_table(args, mm, runner, methods):
    out = ["Dev pairs (../shared/data/mesh/pairs, given noisy inputs): Ea (degrees) / Ev (x 1e-3).", ""]
    cols = ["input"] + methods
    out.append("| pair | faces | " + " | ".join(METHOD_TEXT[c] for c in cols) + " |")
    out.append("|---|---:|" + "---:|" * len(cols))
    means = {c: [] for c in cols}
    for p in PAIRS:
        base = os.path.join(args.shared, "data", "mesh", "pairs", p)
        truth = mm.read_mesh(os.path.join(base, "Original.obj"))
        noisy = os.path.join(base, "Noisy.obj")
        Vn, Fn = mm.read_mesh(noisy)
        s = {"input": runner.score(Vn, Fn, truth[0], truth[1])}
        for m in methods:
            s[m] = runner.run(m, "pair_" + p, noisy, truth)
        for c in cols:
            means[c].append(s[c]["ea"])
        out.append("| %s | %d | %s |" % (p[3:], len(Fn), " | ".join("%.2f / %s" % (s[c]["ea"], fmt_ev(s[c]["ev"]))
                                                                       for c in cols)))
    out.append("| **mean Ea** | | %s |" % " | ".join("**%.2f**" % np.mean(means[c]) for c in cols))
    out.append("")
    runner.save()
    return "\n".join(out)


def scan_report(args, mm, runner):
    """The real scan has no ground truth: faces turned over from the input, how far vertices moved,
    and the time."""
    path = os.path.join(args.shared, "data", "mesh", "scans", "gd_realdata_angel.obj")
    V, F = mm.read_mesh(path)
    F = mm.triangulate(F)
    edge = mean_edge(mm, V, F)
    out = ["Real scan %s (%d faces; no ground truth):" % (os.path.basename(path), len(F)), ""]
    out.append("| method | ms | faces turned > 90 degrees from the input | mean / max move (mean edges) | Ea to the input |")
    out.append("|---|---:|---:|---:|---:|")
    for m in args.methods:
        s = runner.run(m, "scan_angel", path, (V, F), need_output=True)
        Vo, _ = mm.read_mesh(os.path.join(args.work, "out", m, "scan_angel.off"))
        n_in, _ = mm.face_normals(V, F)
        n_out, _ = mm.face_normals(Vo, F)
        turned = int(np.sum(np.einsum("ij,ij->i", n_in, n_out) < 0))
        move = np.linalg.norm(Vo - V, axis=1) / edge
        out.append("| %s | %.0f | %d | %.3f / %.2f | %.2f |" % (METHOD_TEXT[m], s["ms"], turned, move.mean(), move.max(), s["ea"]))
    out.append("")
    out.append("Outputs for a visual check: %s/out/METHOD/scan_angel.off" % args.work)
    out.append("")
    runner.save()
    return "\n".join(out)


def residual_statistics(mm, V, F):
    """The second differences of the noise estimate (stages::estimateMeshNoise) along the vertex
    normals, r = ((I - A)^2 X) . N, each over its deviation under white noise of one local edge
    length: the estimate (1.4826 median |r|), the ratio of the 10 % and 50 % quantiles of |r|, and
    the correlation of r across edges, measured and as white noise would give it."""
    import scipy.sparse as sp
    n = len(V)
    E = mm.edges_unique(F)
    i, j = np.r_[E[:, 0], E[:, 1]], np.r_[E[:, 1], E[:, 0]]
    adj = sp.csr_matrix((np.ones(len(i)), (i, j)), shape=(n, n))
    deg = np.asarray(adj.sum(1)).ravel()
    A = sp.diags(1.0 / np.maximum(deg, 1)) @ adj
    M = (sp.identity(n) - A) @ (sp.identity(n) - A)
    g = np.sqrt(np.asarray(M.multiply(M).sum(1)).ravel())
    L = np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)
    s = np.zeros(n)
    np.add.at(s, E[:, 0], L)
    np.add.at(s, E[:, 1], L)
    ell = s / np.maximum(deg, 1)
    r = np.einsum("ij,ij->i", M @ V, vertex_normals(V, F)) / (g * ell)
    a = np.abs(r)
    C = M @ M.T
    white = np.array(C[E[:, 0], E[:, 1]]).ravel().sum() / np.sqrt(C.diagonal()[E[:, 0]] * C.diagonal()[E[:, 1]]).sum()
    corr = (r[E[:, 0]] * r[E[:, 1]]).sum() / np.sqrt(r[E[:, 0]] ** 2 * r[E[:, 1]] ** 2).sum()
    return 1.4826 * np.median(a), np.quantile(a, 0.1) / np.median(a), corr, white


def statistics_table(args, mm):
    """Why a coarse mesh reads as noisy: its residuals against those of noise on the same mesh."""
    out = ["Residual statistics (boundaries included; Gaussian: q10/q50 = 0.19): estimate (edges), "
           "q10/q50 of |r|, correlation of r across edges / as white noise gives it.", "",
           "| mesh | noise | estimate | q10/q50 | correlation | white |", "|---|---|---:|---:|---:|---:|"]
    for mi, (mesh, rel, half) in enumerate(MESHES):
        if args.half != "all" and half != args.half:
            continue
        V, F = mm.read_mesh(os.path.join(args.shared, "data", "mesh", rel))
        F = mm.triangulate(F)
        edge = mean_edge(mm, V, F)
        for kind, level in [("clean", 0.0), ("normal", 0.05), ("normal", 0.2)]:
            Vn = V if kind == "clean" else add_noise(V, F, edge, kind, level,
                                                   1000 * mi + 100 * KINDS.index(kind) + LEVELS.index(level))
            est, q, corr, white = residual_statistics(mm, Vn, F)
            out.append("| %s | %s %g | %.3f | %.2f | %.3f | %.3f |" % (mesh, kind, level, est, q, corr, white))
    out.append("")
    return "\n".join(out)


def write_torus(path, faces, seed=7):
    """A torus of about @p faces triangles (radii 3 and 1, an n x m grid with n = 1.25 m) with
    Gaussian noise of 0.3 mean edge lengths along the vertex normals, as the perf test makes."""
    m = max(3, int(round(np.sqrt(faces / 2.5))))
    n = int(round(1.25 * m))
    u, v = np.meshgrid(np.arange(n) * 2 * np.pi / n, np.arange(m) * 2 * np.pi / m, indexing="ij")
    V = np.stack([(3 + np.cos(v)) * np.cos(u), (3 + np.cos(v)) * np.sin(u), np.sin(v)], -1).reshape(-1, 3)
    idx = lambda a, b: (a % n) * m + (b % m)
    F = []
    for a in range(n):
        for b in range(m):
            F.append((idx(a, b), idx(a + 1, b), idx(a + 1, b + 1)))
            F.append((idx(a, b), idx(a + 1, b + 1), idx(a, b + 1)))
    F = np.array(F)
    rng = np.random.default_rng(seed)
    E = np.sort(np.r_[F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]], axis=1)
    edge = float(np.mean(np.linalg.norm(V[E[:, 0]] - V[E[:, 1]], axis=1)))
    V = V + vertex_normals(V, F) * rng.normal(0.0, 0.3 * edge, len(V))[:, None]
    with open(path, "w") as fh:
        fh.write("OFF\n%d %d 0\n" % (len(V), len(F)))
        fh.write("".join("%.9g %.9g %.9g\n" % tuple(p) for p in V))
        fh.write("".join("3 %d %d %d\n" % tuple(f) for f in F))


def speed_report(args):
    """trilateral_mesh --bench (both pipelines in one process, 2 threads) and the peak resident
    memory of one default run, on noisy tori of 20k, 100k and 500k triangles."""
    sample = os.path.join(args.build, "bin", "trilateral_mesh")
    out = ["Noisy tori (0.3 edge lengths along the normals), `trilateral_mesh TORUS \"\" --bench --repeat=3 "
           "--threads=2`: whole-filter medians; peak resident memory of `trilateral_mesh TORUS OUT` "
           "(reading and writing included) by /usr/bin/time.", "",
           "| triangles | least squares ms | closed form ms | ratio | impulse removal ms | peak memory MB |",
           "|---:|---:|---:|---:|---:|---:|"]
    for faces in (20000, 100000, 500000):
        path = os.path.join(args.work, "torus_%d.off" % faces)
        if not os.path.exists(path):
            write_torus(path, faces)
        p = subprocess.run([sample, path, "", "--bench", "--repeat=3", "--threads=2"], capture_output=True, text=True)
        ms = {}
        for line in p.stdout.splitlines():
            parts = line.split()
            if line.strip().startswith("whole filter") and parts[-1] == "ms":
                ms["closed" if "closed" in line else "ls"] = float(parts[-2])
            elif line.strip().startswith("impulse removal"):
                ms["impulses"] = float(parts[-2])
        t = subprocess.run(["/usr/bin/time", "-f", "%M", sample, path, os.path.join(args.work, "torus_out.off"),
                            "--threads=2"], capture_output=True, text=True)
        peak = float(t.stderr.strip().splitlines()[-1]) / 1024.0
        out.append("| %d | %.0f | %.0f | %.2f | %.0f | %.0f |" % (
            faces, ms.get("ls", float("nan")), ms.get("closed", float("nan")),
            ms.get("ls", float("nan")) / ms.get("closed", float("nan")), ms.get("impulses", float("nan")), peak))
    out.append("")
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(REPO, "build"), help="standalone build folder")
    ap.add_argument("--shared", default=os.path.join(os.path.dirname(REPO), "shared"),
                    help="folder with data/mesh and tools/meshmetrics.py")
    ap.add_argument("--work", default=None, help="folder for the noisy meshes, outputs and cached scores "
                    "(default BUILD/eval_mesh)")
    ap.add_argument("--half", default="held-out", choices=["held-out", "tune", "all"],
                    help="which meshes to run (tables of the other halves are printed when they were run too)")
    ap.add_argument("--everything", action="store_true", help="run every mesh, print every table")
    ap.add_argument("--methods", default=",".join(METHODS), help="comma-separated: " + ", ".join(METHOD_TEXT))
    ap.add_argument("--pairs", action="store_true", help="also the six dev pairs")
    ap.add_argument("--scan", action="store_true", help="also the real scan (sanity measures, timing)")
    ap.add_argument("--no-noise", action="store_true", help="skip the synthetic noise table")
    ap.add_argument("--speed", action="store_true", help="also the timings on noisy tori of 20k, 100k, 500k triangles")
    ap.add_argument("--statistics", action="store_true",
                    help="also the residual statistics of the noise estimate on the clean and noisy meshes of --half")
    ap.add_argument("--levels", default=",".join("%g" % l for l in LEVELS), help="noise levels to run")
    ap.add_argument("--summary", action="store_true", help="one line per half: mean Ea, rows whose bar is not met")
    ap.add_argument("--jobs", type=int, default=1, help="runs at once")
    ap.add_argument("--threads", type=int, default=2, help="threads per run")
    args = ap.parse_args()
    args.methods = [m for m in args.methods.split(",") if m]
    args.levels = [float(l) for l in args.levels.split(",")]
    args.work = args.work or os.path.join(args.build, "eval_mesh")
    os.makedirs(args.work, exist_ok=True)
    mm = load_metrics(args.shared)
    runner = Runner(args, mm)
    if not args.no_noise:
        rows = evaluate(args, mm, runner)
        halves = ["held-out", "tune", "all"] if args.everything else [args.half]
        if args.summary:
            for h in halves:
                print(summary(rows, h))
        else:
            for h in halves:
                print(noise_tables(rows, args.methods, h))
            print(never_worse_table(rows, args.methods))
    if args.pairs:
        print(pairs_table(args, mm, runner, args.methods + (["trilateral-closed"] if "trilateral" in args.methods else [])))
    if args.scan:
        print(scan_report(args, mm, runner))
    if args.statistics:
        print(statistics_table(args, mm))
    if args.speed:
        print(speed_report(args))


if __name__ == "__main__":
    main()
