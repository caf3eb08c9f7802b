#!/usr/bin/python3
# Written by stitchsim: draws speed-vs-error_bundle.png from speed-vs-error_bundle.csv (paths relative to this script)
import csv, os, sys
here = os.path.dirname(os.path.abspath(__file__))
import matplotlib
matplotlib.use('Agg')
import matplotlib.pyplot as plt
rows = [r for r in csv.reader(l for l in open(os.path.join(here, 'speed-vs-error_bundle.csv')) if not l.startswith('#'))]
head, data = rows[0], rows[1:]
def col(name):
    if name not in head: sys.exit('column ' + name + ' not in the CSV')
    k = head.index(name)
    return [float(r[k]) if r[k] != '' else float('nan') for r in data]
fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
x = col('log10_wall_s')
ax.plot(x, col('knob0'), 'o', label='mass scaling', markersize=3)
ax.plot(x, col('knob1'), 'o', label='loading time', markersize=3)
ax.plot(x, col('knob2'), 'o', label='element length', markersize=3)
ax.plot(x, col('knob3'), 'o', label='safety factor', markersize=3)
ax.plot(x, col('pareto'), 'k-', label='Pareto front', markersize=3)
ax.set_xlabel('log10 wall time [s]')
ax.set_ylabel('log10 relative error')
ax.set_title('bundle: wall time against error')
ax.grid(True, alpha=0.3)
ax.legend()
fig.tight_layout()
fig.savefig(os.path.join(here, 'speed-vs-error_bundle.png'))
