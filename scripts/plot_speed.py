#!/usr/bin/env python3
"""The plot of doc/fast_mode.md: time of the exact trilateral filter, its fast mode and
cv::bilateralFilter (same sigma and window) against sigma at 1024x768, and against image size at
sigma 8, on the synthetic scene of trilateral_bench (CV_32FC1, all threads), measured in one
process. Needs matplotlib (Debian: python3-matplotlib).

    /usr/bin/python3 scripts/plot_speed.py [--build build] [--repeat 3] [--out doc/fast_mode_speed.png]
"""
import argparse
import csv
import io
import os
import subprocess
import sys

import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt


def sweep(bench, sigmas, sizes, repeat):
    out = subprocess.run([bench, 'sweep', '--sigmas=' + sigmas, '--sizes=' + sizes, '--repeat=%d' % repeat],
                         check=True, capture_output=True, text=True).stdout
    comment = [l for l in out.splitlines() if l.startswith('#')]
    rows = list(csv.DictReader(io.StringIO('\n'.join(l for l in out.splitlines() if not l.startswith('#')))))
    return comment, [{k: float(v) for k, v in r.items()} for r in rows]


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    p.add_argument('--build', default=os.path.join(here, '..', 'build'))
    p.add_argument('--repeat', type=int, default=3)
    p.add_argument('--out', default=os.path.join(here, '..', 'doc', 'fast_mode_speed.png'))
    a = p.parse_args()
    bench = os.path.join(a.build, 'bin', 'trilateral_bench')
    note, by_sigma = sweep(bench, '2,4,8,16', '0.786432', a.repeat)
    _, by_size = sweep(bench, '8', '0.3,1,2,4', a.repeat)
    for r in by_sigma + by_size:
        print(r)

    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    styles = [('exact_ms', 'trilateralFilter (exact)', 'o-'), ('fast_ms', 'trilateralFilter (fast)', 's-'),
              ('bilateral_ms', 'cv::bilateralFilter', '^--')]
    for key, label, style in styles:
        left.plot([r['sigma'] for r in by_sigma], [r[key] for r in by_sigma], style, label=label)
        right.plot([r['megapixels'] for r in by_size], [r[key] for r in by_size], style, label=label)
    left.set(xscale='log', yscale='log', xlabel='sigmaSpace (pixels)', ylabel='time (ms)',
             title='1024x768 CV_32FC1')
    left.set_xticks([2, 4, 8, 16])
    left.set_xticklabels(['2', '4', '8', '16'])
    right.set(xscale='log', yscale='log', xlabel='image size (megapixels)', ylabel='time (ms)',
              title='sigmaSpace 8, CV_32FC1')
    right.set_xticks([0.3, 1, 2, 4])
    right.set_xticklabels(['0.3', '1', '2', '4'])
    for ax in (left, right):
        ax.grid(True, which='both', alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(note[0].lstrip('# ') if note else '', fontsize=8)
    fig.tight_layout()
    fig.savefig(a.out, dpi=90)
    print('wrote', a.out)


if __name__ == '__main__':
    sys.exit(main())
